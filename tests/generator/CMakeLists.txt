auvplan_add_test_executable(generator_tests
  main.cpp
  comm_planner_test.cpp
  dubins_test.cpp
  geometry_test.cpp
  gps_path_test.cpp
  mission_test.cpp
  path_planner_test.cpp
  problem_generator_test.cpp
  revisit_planner_test.cpp
  sonar_test.cpp
  survey_planner_test.cpp
  transit_planner_test.cpp
)
target_link_libraries(generator_tests PRIVATE generator model)
