auvplan_add_test_executable(system_tests
  certificate_report_test.cpp
  coverage_check_test.cpp
  dispatcher_test.cpp
  full_model_test.cpp
  lane_planning_test.cpp
  lane_error_check_test.cpp
  lane_geometry_check_test.cpp
  mission_plan_test.cpp
  outputs_test.cpp
  planning_system_test.cpp
  task_planning_test.cpp
)
target_link_libraries(system_tests PRIVATE system generator)
