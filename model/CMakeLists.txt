# model: the typed planning DSL, PDDL reader/writer, grounding, the survey domain. Knows no geometry, search or Z3.
add_library(model
  check.cpp
  condition.cpp
  domain.cpp
  dsl.cpp
  effect.cpp
  error.cpp
  exact_arithmetic.cpp
  expression.cpp
  ground_printing.cpp
  ground_task.cpp
  grounding.cpp
  grounding_compile.cpp
  grounding_instantiate.cpp
  grounding_reachability.cpp
  number.cpp
  pddl_formula_reader.cpp
  pddl_lexer.cpp
  pddl_reader.cpp
  pddl_symbols.cpp
  pddl_writer.cpp
  requirements.cpp
  survey_domain.cpp
  survey_problem.cpp
)
auvplan_target_defaults(model)
target_link_libraries(model PUBLIC Boost::headers)
