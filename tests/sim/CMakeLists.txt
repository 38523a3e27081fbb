auvplan_add_test_executable(sim_tests
  navigation_test.cpp
  guidance_test.cpp
  coverage_test.cpp
  swaths_test.cpp
  confidence_test.cpp
  monte_carlo_test.cpp
  run_exchange_test.cpp
  leg_diagnostics_test.cpp
  report_test.cpp
)
target_link_libraries(sim_tests PRIVATE sim)
