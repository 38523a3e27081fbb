auvplan_add_test_executable(generator_tests
  area_decomposition_test.cpp
  cell_survey_planner_test.cpp
  comm_planner_test.cpp
  detour_test.cpp
  dubins_test.cpp
  examples_test.cpp
  geojson_test.cpp
  geometry_test.cpp
  gps_path_test.cpp
  headland_test.cpp
  imc_map_test.cpp
  imc_plan_test.cpp
  lane_problem_test.cpp
  lawnmower_test.cpp
  mission_adversarial_test.cpp
  mission_areas_test.cpp
  mission_domain_test.cpp
  mission_test.cpp
  navigation_model_test.cpp
  no_go_check_test.cpp
  path_error_test.cpp
  path_planner_test.cpp
  problem_generator_test.cpp
  revisit_planner_test.cpp
  sonar_test.cpp
  survey_planner_test.cpp
  svg_test.cpp
  transit_planner_test.cpp
  uncovered_region_test.cpp
)
target_link_libraries(generator_tests PRIVATE generator model)

# The IMC codec's tests (generator/imc/), one file per unit, and the capture aid imc_tool.
add_subdirectory(imc)
