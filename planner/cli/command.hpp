#pragma once
// The subcommand framework of the `auvplan` program. Each subcommand lives in its own <name>_command.cpp and
// registers itself on the CLI11 app with a function declared in commands.hpp; main.cpp calls them all.
#include <functional>
#include <string>

namespace CLI {
class App;
}

namespace auvplan::cli {

// Exit codes, grouped by meaning (architecture.md): the program's contract with scripts and CI gates.
enum ExitCode : int {
  kSuccess = 0,
  kNo = 1,        // a planning or verification "no": unsolvable, invalid plan, refuted obligation, deadlock
  kBadInput = 2,  // malformed or invalid input
  kInternal = 3,  // a bug
};

// The action of the selected subcommand; it returns the exit code. Exceptions escaping it are mapped by main():
// model::InputError -> kBadInput, anything else -> kInternal.
using CommandAction = std::function<int()>;

// Registers a subcommand on `app`; when the user selects it, `selected` is set to its action.
using CommandRegistrar = void (*)(CLI::App& app, CommandAction& selected);

}  // namespace auvplan::cli
