# Fuzzing (docs/reliability.md). The regression replay test is part of every build; the libFuzzer targets are built
# only with clang and -DAUVPLAN_FUZZ=ON (which also instruments every library with -fsanitize=fuzzer-no-link).
add_library(auvplan_fuzz_targets STATIC fuzz_targets.cpp)
auvplan_target_defaults(auvplan_fuzz_targets)
target_link_libraries(auvplan_fuzz_targets PUBLIC model verify generator)
target_compile_definitions(auvplan_fuzz_targets PRIVATE AUVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Replays every input of tests/fuzz/regressions/<target>/ through its target: no crash, a clean error at most.
auvplan_add_test_executable(fuzz_tests regression_test.cpp)
target_link_libraries(fuzz_tests PRIVATE auvplan_fuzz_targets)

if(AUVPLAN_FUZZ)
  foreach(target pddl_domain pddl_problem pddl_pair plan_file mission imc_packet)
    add_executable(${target}_fuzz ${target}_fuzz.cpp)
    auvplan_target_defaults(${target}_fuzz)
    target_link_libraries(${target}_fuzz PRIVATE auvplan_fuzz_targets)
    target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  endforeach()
  add_custom_target(fuzzers DEPENDS pddl_domain_fuzz pddl_problem_fuzz pddl_pair_fuzz plan_file_fuzz mission_fuzz
                                  imc_packet_fuzz)
endif()
