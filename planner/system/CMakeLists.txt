# system: the planning system of section 3-2 (Algorithm 3.1) on top of every module: the Problem Generator, the Task
# Planner, the exact validator and the certificates, the path, the dispatcher's actions and the report.
# The `planner` library itself stays AUV-free; this is the top layer. It uses no CGAL of its own: the coverage check
# goes through the generator's region interface (generator/area_decomposition.hpp).

add_library(system
  coverage_check.cpp
  certificate_report.cpp
  dispatcher.cpp
  full_model.cpp
  mission_plan.cpp
  outputs.cpp
  planning_system.cpp
  lane_planning.cpp
  lane_error_check.cpp
  lane_geometry_check.cpp
  solvability_check.cpp
  sub_problem.cpp
  task_planning.cpp
)
auvplan_target_defaults(system)
find_package(Threads REQUIRED)
target_link_libraries(system PUBLIC model planner verify generator nlohmann_json::nlohmann_json PRIVATE Threads::Threads)
