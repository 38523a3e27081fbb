auvplan_add_test_executable(system_tests
  main.cpp
  planning_system_test.cpp
)
target_link_libraries(system_tests PRIVATE system generator)
