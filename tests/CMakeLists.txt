# doctest's main, compiled once for all test executables (its implementation is a heavy translation unit).
add_library(auvplan_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(auvplan_doctest_main PRIVATE doctest::doctest)
auvplan_target_defaults(auvplan_doctest_main)

# One doctest executable per module; every test case is registered with CTest.
function(auvplan_add_test_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE doctest::doctest auvplan_doctest_main)
  auvplan_target_defaults(${name})
  target_compile_definitions(${name} PRIVATE AUVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             AUVPLAN_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  doctest_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 300)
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
