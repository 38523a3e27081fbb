#pragma once
// A vehicle for dispatch tests without DUNE: a TCP server on the loopback (port 0, the system's choice) that speaks
// IMC with the project's codec as DUNE's back seat server does: it streams EstimatedState from address 0x001E, answers
// a PlanControl START with SUCCESS or FAILURE (the same request_id), then flies the plan's points (each sample 1 m to
// the left of the path, 10 m apart at 1.2 m/s of its clock) with PlanControlState EXECUTING per maneuver and ends READY
// with last_outcome SUCCESS; or keeps executing until a PlanControl STOP comes, answered with SUCCESS and READY.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "generator/imc/message.hpp"

namespace auvplan::cli_test {

class FakeLink;  // the accepted connection (fake_vehicle.cpp)

class FakeVehicle {
 public:
  // CompleteDrifting: as Complete, but pushed kDriftM off the second survey leg of the first plan (most at its
  // middle). Any plan may be replaced by a new START while flying; the fake flies far faster than real time, so after
  // the drifted leg and after each PopUp (where auvplan's dispatcher re-plans) it holds up to hold_for_start_ms for a
  // START before it goes on.
  enum class Behaviour { Complete, CompleteDrifting, Refuse, RunUntilStopped };
  static constexpr std::uint16_t kAddress = 0x001E;
  static constexpr double kHomeLatDeg = 41.1850, kHomeLonDeg = -8.7062;
  static constexpr double kLateralOffsetM = 1.0;
  static constexpr double kDriftM = 40.0;

  explicit FakeVehicle(Behaviour behaviour, std::string refusal = "maneuver depth beyond limits",
                       int hold_for_start_ms = 0);
  FakeVehicle(const FakeVehicle&) = delete;
  FakeVehicle& operator=(const FakeVehicle&) = delete;
  ~FakeVehicle();

  std::uint16_t port() const { return port_; }
  bool received_stop() const { return received_stop_; }
  // The START request it received (none before), the vehicle seconds from its reply to the plan's end.
  std::optional<imc::PlanControl> start_request() const;
  double flown_s() const { return flown_s_; }
  // The plans a START switched to while it flew (re-plans), in order.
  std::vector<imc::PlanSpecification> switched_to() const;

 private:
  void serve();
  // Flies `plan` from its first maneuver; a START received meanwhile ends the flight and is returned.
  std::optional<imc::PlanControl> fly(FakeLink& link, const imc::PlanSpecification& plan, bool first_plan, double& t);
  Behaviour behaviour_;
  std::string refusal_;
  int hold_for_start_ms_ = 0;
  int listener_ = -1;
  std::uint16_t port_ = 0;
  std::atomic<bool> received_stop_{false};
  std::atomic<bool> closing_{false};  // the destructor: stop waiting for a dispatcher
  std::atomic<double> flown_s_{0.0};
  mutable std::mutex mutex_;
  std::optional<imc::PlanControl> start_;
  std::vector<imc::PlanSpecification> switched_to_;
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
