auvplan_add_test_executable(imc_tests
  codec_test.cpp
  crc16_test.cpp
  json_test.cpp
  message_test.cpp
  wire_test.cpp
)
target_link_libraries(imc_tests PRIVATE imc)
