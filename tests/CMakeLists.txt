# doctest's main, compiled once for all test executables (its implementation is a heavy translation unit).
add_library(auvplan_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(auvplan_doctest_main PRIVATE doctest::doctest)
auvplan_target_defaults(auvplan_doctest_main)

# One doctest executable per module; every test case is registered with CTest.
# auvplan_add_test_executable(NAME [SERIAL] SOURCES...): SERIAL runs each of its tests with no other test beside
# it (RUN_SERIAL): the MPI tests start two ranks that spin while they wait, which starves the time-limited planning
# tests running next to them on a 2-core machine.
function(auvplan_add_test_executable name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SERIAL" "" "")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE doctest::doctest auvplan_doctest_main)
  auvplan_target_defaults(${name})
  target_compile_definitions(${name} PRIVATE AUVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             AUVPLAN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  set(serial FALSE)
  if(arg_SERIAL)
    set(serial TRUE)
  endif()
  doctest_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 300 RUN_SERIAL ${serial})
endfunction()

add_subdirectory(model)
add_subdirectory(planner)
if(AUVPLAN_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(verify)
add_subdirectory(sim)
add_subdirectory(generator)
add_subdirectory(cli)
add_subdirectory(system)
add_subdirectory(fuzz)
