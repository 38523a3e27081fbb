# sim: the simulated vehicle, navigation, guidance, coverage and Monte Carlo (docs/simulation.md).
# Depends on generator/ (the path type, and the vehicle description and its error model) and on model/ (errors).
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
  confidence.cpp
  run_exchange.cpp
  monte_carlo.cpp
  report.cpp
  leg_diagnostics.cpp
)
auvplan_target_defaults(sim)
target_link_libraries(sim PUBLIC model generator Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE CGAL::CGAL Threads::Threads)
auvplan_cgal_sources(coverage.cpp)
