# sim: the simulated vehicle, navigation, guidance, coverage and Monte Carlo (docs/simulation.md).
# Depends on the path type of generator/ (header generator/path.hpp) and on model/ (errors).
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)

add_library(sim
  random.cpp
  vehicle.cpp
  current.cpp
  sensors.cpp
  axis_filter.cpp
  dvl_filter.cpp
  navigation.cpp
  segment_geometry.cpp
  pid.cpp
  guidance.cpp
  simulation.cpp
  swaths.cpp
  coverage.cpp
  progress.cpp
  monte_carlo.cpp
  report.cpp
  leg_diagnostics.cpp
)
auvplan_target_defaults(sim)
target_link_libraries(sim PUBLIC model Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE CGAL::CGAL Threads::Threads)
if(AUVPLAN_SANITIZE)
  # CGAL's Arrangement_2 iterators static_cast a face base to the derived face type, which UBSan's vptr check reports
  # as a bad downcast (a false positive of the library, not of our code); every other check stays on for this file.
  set_source_files_properties(coverage.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr")
endif()
