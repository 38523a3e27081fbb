auvplan_add_test_executable(verify_tests
  plan_file_test.cpp
  planner_property_test.cpp
  rational_test.cpp
  smt_certificate_test.cpp
  smt_deadlock_test.cpp
  smt_invariants_test.cpp
  smt_loss_test.cpp
  smt_optimality_test.cpp
  ../planner/test_tasks.cpp
  ../bench/survey_bench_problems.cpp
  certificate_costs_test.cpp
  certificate_dominance_test.cpp
  optimality_certificate_check_test.cpp
  optimality_certificate_file_test.cpp
  validator_cross_test.cpp
  validator_pddl_test.cpp
  validator_adversarial_test.cpp
  validator_mutation_test.cpp
  validator_test.cpp
  survey_lanes_validation_test.cpp
)
target_link_libraries(verify_tests PRIVATE verify planner)
if(Z3_EXECUTABLE)
  target_compile_definitions(verify_tests PRIVATE AUVPLAN_Z3_EXECUTABLE="${Z3_EXECUTABLE}")
endif()
