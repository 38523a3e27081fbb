# verify: SMT encodings (Z3), invariant obligations, deadlock BMC, optimality certificates, plan validator.
add_library(verify
  certificate.cpp
  certificate_costs.cpp
  certificate_dominance.cpp
  certificate_step.cpp
  compact_state.cpp
  counterexample_problem.cpp
  deadlock.cpp
  evaluator.cpp
  ground_encoder.cpp
  invariant_file.cpp
  invariants.cpp
  lifted_encoder.cpp
  loss.cpp
  obligation.cpp
  optimality.cpp
  optimality_certificate_check.cpp
  optimality_certificate_file.cpp
  plan_file.cpp
  rational.cpp
  sha256.cpp
  state.cpp
  validator.cpp
  z3_run.cpp
)
auvplan_target_defaults(verify)
target_link_libraries(verify PUBLIC model PRIVATE auvplan_z3 nlohmann_json::nlohmann_json)
