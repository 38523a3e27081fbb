auvplan_add_test_executable(model_tests
  main.cpp
  number_test.cpp
)
target_link_libraries(model_tests PRIVATE model)
