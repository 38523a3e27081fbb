# planner: generic numeric heuristic search over model::GroundTask (knows nothing of AUVs).
add_library(planner
  best_first_search.cpp
  compiled_expression.cpp
  application_bounds.cpp
  compiled_task.cpp
  cost_model.cpp
  goal_rate_heuristic.cpp
  heuristic.cpp
  lazy_search.cpp
  operator_counting.cpp
  plan.cpp
  plan_improvement.cpp
  producer_contexts.cpp
  planner.cpp
  proof_log.cpp
  reachability.cpp
  numeric_dominance.cpp
  relaxation_heuristic.cpp
  state_registry.cpp
)
auvplan_target_defaults(planner)
target_link_libraries(planner PUBLIC model)
# GLPK (Debian libglpk-dev) solves the LPs of the operator-counting heuristic; its header stays in operator_counting.cpp.
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
target_include_directories(planner SYSTEM PRIVATE ${GLPK_INCLUDE_DIR})
target_link_libraries(planner PRIVATE ${GLPK_LIBRARY})
