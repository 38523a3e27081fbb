auvplan_add_test_executable(model_tests
  check_test.cpp
  dsl_test.cpp
  ground_printing_test.cpp
  grounding_test.cpp
  grounding_ipc_test.cpp
  number_test.cpp
  pddl_adversarial_test.cpp
  pddl_lexer_test.cpp
  pddl_reader_test.cpp
  pddl_symbols_test.cpp
  pddl_writer_test.cpp
  requirements_test.cpp
  survey_domain_test.cpp
  survey_domain_variant_test.cpp
  survey_problem_test.cpp
)
target_link_libraries(model_tests PRIVATE model)
