# The `auvplan` program: one executable, one source file per subcommand. Sits on top of every module.
add_executable(auvplan
  main.cpp
  output.cpp
  domain_command.cpp
  generate_command.cpp
  ground_command.cpp
  plan_command.cpp
  resource_limits.cpp
  sim_scenario.cpp
  simulate_command.cpp
  solve_command.cpp
  validate_command.cpp
  verify_command.cpp
)
auvplan_target_defaults(auvplan)
target_link_libraries(auvplan PRIVATE model generator verify system sim CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(auvplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
