auvplan_add_test_executable(model_tests
  main.cpp
  dsl_test.cpp
  number_test.cpp
  survey_domain_test.cpp
)
target_link_libraries(model_tests PRIVATE model)
