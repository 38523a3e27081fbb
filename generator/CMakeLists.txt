# generator: mission files, the Problem Generator's sub-planners, the Dubins/helix Path Planner, exporters, and
# imc/: the IMC 5.4 binary format (LSTS's Inter-Module Communication protocol, as DUNE and Neptus speak it) for the
# messages auvplan writes and reads, with auvplan's JSON form of them. Its message tables are written by hand from
# IMC.xml's facts (ids, field order, types, units); no IMC.xml and no generated IMC code is part of the project.
# CGAL and GeographicLib stay inside geometry.cpp, area_region.cpp and geodesy.cpp (private dependencies).
find_package(CGAL REQUIRED)
find_library(GEOGRAPHICLIB_LIBRARY NAMES Geographic GeographicLib REQUIRED)
find_path(GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/LocalCartesian.hpp REQUIRED)

add_library(generator
  area_decomposition.cpp
  area_region.cpp
  cell_survey_planner.cpp
  comm_planner.cpp
  detour.cpp
  dubins.cpp
  geodesy.cpp
  geojson.cpp
  geometry.cpp
  gps_path.cpp
  gps_planner.cpp
  headland.cpp
  imc_map.cpp
  imc_plan.cpp
  json_reader.cpp
  lawnmower.cpp
  layout.cpp
  lane_problem.cpp
  mission.cpp
  navigation_error.cpp
  no_go_check.cpp
  navigation_model.cpp
  path.cpp
  path_error.cpp
  path_planner.cpp
  problem_generator.cpp
  revisit_planner.cpp
  sonar.cpp
  survey_planner.cpp
  svg.cpp
  transit_planner.cpp
  uncovered_region.cpp
  vehicle_model.cpp
  via_pairs.cpp
  imc/codec.cpp
  imc/crc16.cpp
  imc/json.cpp
  imc/message.cpp
  imc/plan_check.cpp
  imc/plan_limits_json.cpp
  imc/stream_reader.cpp
  imc/wire.cpp
)
auvplan_target_defaults(generator)
target_link_libraries(generator PUBLIC model Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE CGAL::CGAL ${GEOGRAPHICLIB_LIBRARY})
target_include_directories(generator SYSTEM PRIVATE ${GEOGRAPHICLIB_INCLUDE_DIR})

# CGAL's arrangements (under its Boolean set operations) downcast their face iterators to a type the object is not,
# which UBSan's vptr check reports (CGAL's idiom, not ours): the one file using them is built without that check.
if(AUVPLAN_SANITIZE)
  set_source_files_properties(area_region.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
