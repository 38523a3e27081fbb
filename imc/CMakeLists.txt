# imc: the IMC 5.4 binary format (LSTS's Inter-Module Communication protocol, as DUNE and Neptus speak it) for the
# messages auvplan writes and reads, and auvplan's JSON form of them. The message tables are written by hand from
# IMC.xml's facts (ids, field order, types, units); no IMC.xml and no generated IMC code is part of the project.
add_library(imc
  codec.cpp
  crc16.cpp
  json.cpp
  message.cpp
  plan_check.cpp
  wire.cpp
)
auvplan_target_defaults(imc)
target_link_libraries(imc PUBLIC model nlohmann_json::nlohmann_json)
