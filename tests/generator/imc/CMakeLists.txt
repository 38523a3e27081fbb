auvplan_add_test_executable(imc_tests
  codec_dune_test.cpp
  codec_test.cpp
  crc16_test.cpp
  json_test.cpp
  message_test.cpp
  plan_check_test.cpp
  stream_reader_test.cpp
  wire_test.cpp
)
target_link_libraries(imc_tests PRIVATE generator)

# A test aid for looking into IMC streams and writing the captured packets of tests/generator/imc/data (its README).
add_executable(imc_tool imc_tool.cpp)
auvplan_target_defaults(imc_tool)
target_link_libraries(imc_tool PRIVATE generator)
