# system: the planning system of section 3-2 (Algorithm 3.1) on top of every module: the Problem Generator, the Task
# Planner, the exact validator and the certificates, the path, the dispatcher's actions and the report.
# The `planner` library itself stays AUV-free; this is the top layer. CGAL stays inside coverage_check.cpp.
find_package(CGAL REQUIRED)

add_library(system
  coverage_check.cpp
  certificate_report.cpp
  dispatcher.cpp
  full_model.cpp
  mission_plan.cpp
  outputs.cpp
  planning_system.cpp
  sub_problem.cpp
  task_planning.cpp
)
auvplan_target_defaults(system)
target_link_libraries(system PUBLIC model planner verify generator nlohmann_json::nlohmann_json PRIVATE CGAL::CGAL)
# CGAL's headers, instantiated only in coverage_check.cpp, trip two false positives under the sanitizers: GCC 12 at -O2
# with -fsanitize=address reports -Wmaybe-uninitialized inside Epic_converter, and UBSan's vptr check reports the
# Arrangement_2 iterators' downcast of Arr_face to its derived Face (CGAL issues 5241 and 9140). Both are in the
# library, not in this file; the rest of the program keeps every check.
set_source_files_properties(coverage_check.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized;-fno-sanitize=vptr")
