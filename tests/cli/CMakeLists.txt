# End-to-end tests of the auvplan program: exit codes, stdout/stderr, JSON.
auvplan_add_test_executable(cli_tests
  run_program.cpp
  fake_vehicle.cpp
  dispatch_command_test.cpp
  dispatch_replan_test.cpp
  dispatch_session_test.cpp
  campaign_cells_test.cpp
  campaign_command_test.cpp
  campaign_file_test.cpp
  campaign_plan_cache_test.cpp
  campaign_plot_test.cpp
  campaign_results_test.cpp
  coverage_selection_test.cpp
  lane_candidate_test.cpp
  model_check_test.cpp
  domain_command_test.cpp
  generate_command_test.cpp
  plan_command_test.cpp
  ground_command_test.cpp
  resource_limits_test.cpp
  simulate_command_test.cpp
  solve_command_test.cpp
  validate_command_test.cpp
  verify_command_test.cpp
)
target_link_libraries(cli_tests PRIVATE cli_support model nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE AUVPLAN_PROGRAM="$<TARGET_FILE:auvplan>")
add_dependencies(cli_tests auvplan)

# auvplan under mpirun against the single process (tests/cli/mpi_ranks_test.cpp): only when built with MPI.
if(AUVPLAN_WITH_MPI)
  auvplan_add_test_executable(mpi_tests SERIAL run_program.cpp mpi_ranks_test.cpp)
  target_link_libraries(mpi_tests PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(mpi_tests PRIVATE AUVPLAN_PROGRAM="$<TARGET_FILE:auvplan>"
                                               AUVPLAN_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(mpi_tests auvplan)
endif()
