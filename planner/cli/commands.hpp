#pragma once
// One registrar per subcommand (add yours here and in main.cpp's list).
#include "planner/cli/command.hpp"

namespace auvplan::cli {

void register_campaign_command(CLI::App& app, CommandAction& selected);
void register_dispatch_command(CLI::App& app, CommandAction& selected);
void register_domain_command(CLI::App& app, CommandAction& selected);
void register_generate_command(CLI::App& app, CommandAction& selected);
void register_ground_command(CLI::App& app, CommandAction& selected);
void register_plan_command(CLI::App& app, CommandAction& selected);
void register_simulate_command(CLI::App& app, CommandAction& selected);
void register_solve_command(CLI::App& app, CommandAction& selected);
void register_validate_command(CLI::App& app, CommandAction& selected);
void register_verify_command(CLI::App& app, CommandAction& selected);

}  // namespace auvplan::cli
