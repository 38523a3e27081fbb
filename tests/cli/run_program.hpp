#pragma once
// Runs the auvplan program in a child process, capturing its exit code, stdout and stderr.
#include <string>
#include <vector>

namespace auvplan::cli_test {

struct ProgramResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs AUVPLAN_PROGRAM with `arguments` (each passed as one argument, no shell).
ProgramResult run_auvplan(const std::vector<std::string>& arguments);

// Runs the program command[0] (a path) with the rest as its arguments, with `environment` ("NAME=value") added to
// the child's environment only.
ProgramResult run_program(const std::vector<std::string>& command, const std::vector<std::string>& environment = {});

// The whole content of a file ("" when it cannot be read).
std::string slurp(const std::string& path);

// A file in a fresh temporary directory, removed with the directory at exit.
std::string temporary_file(const std::string& name, const std::string& content);

}  // namespace auvplan::cli_test
