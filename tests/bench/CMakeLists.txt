# Benchmarks: executables, not tests (run by hand; results in docs/).
add_executable(ground_bench ground_bench.cpp)
target_link_libraries(ground_bench PRIVATE model)
auvplan_target_defaults(ground_bench)
target_compile_definitions(ground_bench PRIVATE AUVPLAN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

add_executable(planner_bench planner_bench.cpp survey_bench_problems.cpp)
target_link_libraries(planner_bench PRIVATE planner verify model)
auvplan_target_defaults(planner_bench)
target_compile_definitions(planner_bench PRIVATE AUVPLAN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

add_executable(smt_bench smt_bench.cpp survey_bench_problems.cpp)
target_link_libraries(smt_bench PRIVATE planner verify model)
auvplan_target_defaults(smt_bench)

add_executable(survey_pddl survey_pddl.cpp survey_bench_problems.cpp)
target_link_libraries(survey_pddl PRIVATE model)
auvplan_target_defaults(survey_pddl)

add_executable(lane_error_bench lane_error_bench.cpp)
target_link_libraries(lane_error_bench PRIVATE system generator)
auvplan_target_defaults(lane_error_bench)
