# The `auvplan` program: one executable, one source file per subcommand. Sits on top of every module.
# What more than one subcommand uses, and the cli tests test directly: the simulated scenario of a mission, the
# statistical check of its coverage requirement, and dispatch's session logic, planned route, track and TCP link.
add_library(cli_support STATIC
  campaign_file.cpp
  campaign_cells.cpp
  campaign_results.cpp
  campaign_plan_cache.cpp
  campaign_plot.cpp
  sim_scenario.cpp
  navigation_summary.cpp
  model_check.cpp
  coverage_selection.cpp
  lane_candidate.cpp
  planned_route.cpp
  dispatch_session.cpp
  dispatch_replan.cpp
  flown_track.cpp
  imc_tcp.cpp
)
auvplan_target_defaults(cli_support)
target_link_libraries(cli_support PUBLIC generator sim system verify nlohmann_json::nlohmann_json)

add_executable(auvplan
  main.cpp
  mpi_ranks.cpp
  campaign_command.cpp
  output.cpp
  dispatch_command.cpp
  domain_command.cpp
  generate_command.cpp
  ground_command.cpp
  plan_command.cpp
  resource_limits.cpp
  simulate_command.cpp
  solve_command.cpp
  validate_command.cpp
  verify_command.cpp
)
auvplan_target_defaults(auvplan)
target_link_libraries(auvplan PRIVATE cli_support model generator verify system sim CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(auvplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# mpi_ranks.cpp alone includes mpi.h; built without MPI it only refuses a launch by mpirun of several processes.
if(AUVPLAN_WITH_MPI)
  set_source_files_properties(mpi_ranks.cpp PROPERTIES COMPILE_DEFINITIONS AUVPLAN_WITH_MPI=1)
  target_link_libraries(auvplan PRIVATE MPI::MPI_CXX)
else()
  set_source_files_properties(mpi_ranks.cpp PROPERTIES COMPILE_DEFINITIONS AUVPLAN_WITH_MPI=0)
endif()
