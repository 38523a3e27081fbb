// auvplan: a verified mission planner for AUV side-scan-sonar surveys. One program, one subcommand per job.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <memory>

#include "model/error.hpp"
#include "planner/cli/commands.hpp"
#include "planner/cli/mpi_ranks.hpp"

namespace {

int run_command(int argc, char** argv) {
  using namespace auvplan::cli;
  CLI::App app{"auvplan: verified mission planning for AUV side-scan-sonar surveys"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "auvplan 0.1.0");

  CommandAction selected;
  for (const CommandRegistrar registrar : {
           &register_campaign_command,
           &register_dispatch_command,
           &register_domain_command,
           &register_generate_command,
           &register_ground_command,
           &register_plan_command,
           &register_simulate_command,
           &register_solve_command,
           &register_validate_command,
           &register_verify_command,
       }) {
    registrar(app, selected);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kSuccess : kBadInput;
  }
  try {
    return selected ? selected() : kBadInput;
  } catch (const auvplan::model::InputError& e) {
    std::cerr << "auvplan: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "auvplan: internal error: " << e.what() << "\n";
    return kInternal;
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace auvplan::cli;
  std::unique_ptr<MpiSession> mpi;  // under mpirun: every rank runs the command, rank 0 reports (mpi_ranks.hpp)
  try {
    mpi = std::make_unique<MpiSession>();
  } catch (const auvplan::model::InputError& e) {
    std::cerr << "auvplan: error: " << e.what() << "\n";
    return kBadInput;
  }
  return mpi->finish(run_command(argc, argv));
}
