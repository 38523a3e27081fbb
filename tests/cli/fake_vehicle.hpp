#pragma once
// A vehicle for dispatch tests without DUNE: a TCP server on the loopback (port 0, the system's choice) that speaks
// IMC with the project's codec as DUNE's back seat server does: it streams EstimatedState from address 0x001E, answers
// a PlanControl START with SUCCESS or FAILURE (the same request_id), then flies the plan's points (each sample 1 m to
// the left of the path, 10 m apart at 1.2 m/s of its clock) with PlanControlState EXECUTING per maneuver and ends READY with
// last_outcome SUCCESS; or keeps executing until a PlanControl STOP comes, answered with SUCCESS and READY.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "generator/imc/message.hpp"

namespace auvplan::cli_test {

class FakeVehicle {
 public:
  enum class Behaviour { Complete, Refuse, RunUntilStopped };
  static constexpr std::uint16_t kAddress = 0x001E;
  static constexpr double kHomeLatDeg = 41.1850, kHomeLonDeg = -8.7062;
  static constexpr double kLateralOffsetM = 1.0;

  explicit FakeVehicle(Behaviour behaviour, std::string refusal = "maneuver depth beyond limits");
  FakeVehicle(const FakeVehicle&) = delete;
  FakeVehicle& operator=(const FakeVehicle&) = delete;
  ~FakeVehicle();

  std::uint16_t port() const { return port_; }
  bool received_stop() const { return received_stop_; }
  // The START request it received (none before), the vehicle seconds from its reply to the plan's end.
  std::optional<imc::PlanControl> start_request() const;
  double flown_s() const { return flown_s_; }

 private:
  void serve();
  Behaviour behaviour_;
  std::string refusal_;
  int listener_ = -1;
  std::uint16_t port_ = 0;
  std::atomic<bool> received_stop_{false};
  std::atomic<bool> closing_{false};  // the destructor: stop waiting for a dispatcher
  std::atomic<double> flown_s_{0.0};
  mutable std::mutex mutex_;
  std::optional<imc::PlanControl> start_;
  std::thread thread_;
};

// A small plan at the fake vehicle's home (or `north_m` north of it): a straight level leg 200 m north at 5 m depth, a
// PopUp, a leg 100 m east.
imc::PlanSpecification small_plan(double north_m = 0.0);
// A plan directory as `auvplan plan` writes it (vehicle_plan.imc, vehicle_limits.json) in a fresh temporary
// directory, removed with the object.
struct PlanDir {
  PlanDir(const imc::PlanSpecification& plan, double max_depth_m);
  PlanDir(const PlanDir&) = delete;
  PlanDir& operator=(const PlanDir&) = delete;
  ~PlanDir();
  std::string path;
};

}  // namespace auvplan::cli_test
