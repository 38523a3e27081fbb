# planner: generic numeric heuristic search over model::GroundTask (knows nothing of AUVs).
add_library(planner
  best_first_search.cpp
  compiled_expression.cpp
  compiled_task.cpp
  cost_model.cpp
  heuristic.cpp
  plan.cpp
  planner.cpp
  reachability.cpp
  relaxation_heuristic.cpp
  state_registry.cpp
)
auvplan_target_defaults(planner)
target_link_libraries(planner PUBLIC model)
