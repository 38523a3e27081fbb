cmake_minimum_required(VERSION 3.25)
project(auvplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(AUVPLAN_CCACHE ccache)
if(AUVPLAN_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${AUVPLAN_CCACHE})
endif()

option(AUVPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AUVPLAN_BENCHMARKS "Build the benchmark programs of tests/bench (measured in Release builds)" ON)

# Shared warnings: every target links this, so warnings are errors everywhere.
add_library(auvplan_warnings INTERFACE)
target_compile_options(auvplan_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports -Wrestrict on ordinary std::string concatenation at -O2 (GCC bug 105329).
  target_compile_options(auvplan_warnings INTERFACE -Wno-restrict)
endif()

add_library(auvplan_sanitizers INTERFACE)
if(AUVPLAN_SANITIZE)
  target_compile_options(auvplan_sanitizers INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                                                      -fno-omit-frame-pointer)
  target_link_options(auvplan_sanitizers INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all)
  # Tests that bound times or memory allow for the sanitizers' overhead (clang defines no __SANITIZE_ADDRESS__).
  target_compile_definitions(auvplan_sanitizers INTERFACE AUVPLAN_SANITIZED=1)
endif()

# libFuzzer targets (tests/fuzz, docs/reliability.md): clang only; every target gets coverage instrumentation.
option(AUVPLAN_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(AUVPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AUVPLAN_FUZZ=ON needs clang (CXX=clang++)")
  endif()
  target_compile_options(auvplan_sanitizers INTERFACE -fsanitize=fuzzer-no-link)
  target_link_options(auvplan_sanitizers INTERFACE -fsanitize=fuzzer-no-link)
endif()

# Project-wide defaults for every auvplan target: the source root on the include path, warnings, sanitizers.
function(auvplan_target_defaults target)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC auvplan_warnings auvplan_sanitizers)
endfunction()

# The few translation units that instantiate CGAL (call from the directory that adds them to a target). CGAL's headers
# trip two false positives that are the library's, not ours: GCC 12 at -O2 with -fsanitize=address reports
# -Wmaybe-uninitialized inside Epic_converter, and UBSan's vptr check reports the Arrangement_2 iterators' downcast of
# Arr_face to its derived face (CGAL issues 5241 and 9140). Those files alone drop the two; every other check stays.
function(auvplan_cgal_sources)
  set(options "")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND options -Wno-maybe-uninitialized)
  endif()
  if(AUVPLAN_SANITIZE)
    list(APPEND options -fno-sanitize=vptr)
  endif()
  if(options)
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS "${options}")
  endif()
endfunction()

# MPI (issue 18): `mpirun -np N auvplan simulate ...` spreads the Monte Carlo runs over the ranks (planner/cli/mpi_ranks.*,
# the only code that includes mpi.h). On when an MPI is found; without it auvplan builds and runs as one process.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only: no deprecated C++ bindings
find_package(MPI COMPONENTS CXX)
option(AUVPLAN_WITH_MPI "Build the MPI runs of the Monte Carlo (needs an MPI, e.g. Open MPI)" ${MPI_CXX_FOUND})
if(AUVPLAN_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "AUVPLAN_WITH_MPI=ON but no MPI was found (Debian: openmpi-bin libopenmpi-dev)")
endif()

find_package(Boost 1.74 REQUIRED)
find_package(doctest REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Debian's libz3-dev ships no CMake package: find the library and the C++ header directly.
find_path(Z3_INCLUDE_DIR z3++.h REQUIRED)
find_library(Z3_LIBRARY z3 REQUIRED)
find_program(Z3_EXECUTABLE z3)
add_library(auvplan_z3 INTERFACE)
target_include_directories(auvplan_z3 SYSTEM INTERFACE ${Z3_INCLUDE_DIR})
target_link_libraries(auvplan_z3 INTERFACE ${Z3_LIBRARY})

enable_testing()
include(doctest)

# Modules, in dependency order: model <- planner, verify, generator <- sim <- the program.
add_subdirectory(model)
add_subdirectory(planner)
add_subdirectory(verify)
add_subdirectory(generator)
add_subdirectory(sim)
add_subdirectory(proofs)
add_subdirectory(planner/system)
add_subdirectory(planner/cli)
add_subdirectory(tests)
