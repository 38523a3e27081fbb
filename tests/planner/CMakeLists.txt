auvplan_add_test_executable(planner_tests
  test_tasks.cpp
  best_first_search_test.cpp
  compiled_expression_test.cpp
  compiled_task_test.cpp
  cost_model_test.cpp
  heuristic_test.cpp
  lazy_search_test.cpp
  numeric_dominance_test.cpp
  operator_counting_test.cpp
  plan_improvement_test.cpp
  plan_test.cpp
  proof_log_test.cpp
  planner_test.cpp
  reachability_test.cpp
  state_registry_test.cpp
)
target_link_libraries(planner_tests PRIVATE planner)
