#pragma once
// The decisions of `auvplan dispatch`, without a network: IMC packets from the vehicle and the time in, packets to
// send and the plan's outcome out (planner/cli/imc_tcp.hpp carries the bytes). The sequence, as DUNE's plan
// supervisor speaks it (../shared/dune/README.md):
//   1. wait for the vehicle's first EstimatedState: its source address is where requests go (DUNE's plan engine
//      ignores requests to other addresses), its position the place the plan must be near;
//   2. send PlanControl{REQUEST, START, request_id, plan_id, arg = the PlanSpecification};
//   3. the reply with that request_id: SUCCESS ("plan loaded") or FAILURE (the vehicle's reason in `info`);
//   4. follow PlanControlState (the maneuver executing) and EstimatedState (the track) until the plan, once seen
//      executing, is no longer: last_outcome SUCCESS is completed, FAILURE failed;
//   5. with re-planning on (dispatch --replan), after a GPS fix or a survey leg flown off its line the session asks
//      for a re-plan (take_replan_request); the command plans what is left and switch_plan sends it as a new START,
//      which DUNE's plan engine takes while executing ("switching to new plan"); its reply and states are then
//      followed as the first plan's;
//   6. at the time limit, send PlanControl{REQUEST, STOP} and wait for its reply (DUNE answers SUCCESS, then READY with
//      last_outcome FAILURE): stopped, with whether the vehicle confirmed the stop in stop_timeout_s.
// Times: `now_s` is the dispatcher's clock (limits and timeouts); durations and the track use the vehicle's packet
// timestamps (DUNE's simulated clock runs 10 x faster with -c feas-xplore-sim).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "generator/imc/codec.hpp"
#include "generator/imc/plan_check.hpp"
#include "planner/cli/planned_route.hpp"

namespace auvplan::cli {

struct DispatchConfig {
  imc::PlanSpecification plan;
  std::uint16_t own_address = 0x4001;  // a CCU address in IMC's range for consoles
  std::uint16_t request_id = 1;
  double time_limit_s = 0.0;                     // 0: none
  double vehicle_timeout_s = 10.0;               // for the first EstimatedState
  double answer_timeout_s = 30.0;                // for the reply to START
  double stop_timeout_s = 5.0;                   // for the reply to STOP
  double max_distance_from_vehicle_m = 20000.0;  // every maneuver within this of where the vehicle is
  double progress_interval_s = 10.0;             // vehicle seconds between progress lines
  // START with FLG_IGNORE_ERRORS: DUNE then goes on with the plan through errors of entities that are not vital
  // (its Daemon's "CPU usage is too high" on a loaded machine aborts a simulated plan otherwise). Not for a real dive.
  bool ignore_errors = false;
  // Re-planning (dispatch --replan): ask for a re-plan after a GPS fix (a position jump) that moved the estimate
  // farther than the 3-sigma the vehicle flew with before it (what was imaged then was off by more than the plan
  // allowed), and when a straight level leg is flown farther than replan_cross_track_m off its line (once per maneuver;
  // 0: never). The 3-sigma is the planner's linear model (dispatch_replan.hpp): from initial_uncertainty_m, growing
  // growth_straight_per_m per metre of the track on straight level legs and growth_turning_per_m elsewhere,
  // fix_uncertainty_m after a fix (at the surface in a PopUp, or a position jump).
  bool replan = false;
  double replan_cross_track_m = 0.0;
  double initial_uncertainty_m = 0.0, growth_straight_per_m = 0.0, growth_turning_per_m = 0.0;
  double fix_uncertainty_m = 0.0;
};

struct TrackSample {
  double t_s = 0.0;  // vehicle time since the plan was loaded
  double lat_deg = 0.0, lon_deg = 0.0, depth_m = 0.0;
  std::string man_id;                   // the maneuver executing (empty before the first PlanControlState)
  std::optional<double> cross_track_m;  // against the maneuver's path, where it has one
  bool straight_leg = false;            // the maneuver is a straight level leg (a survey leg in auvplan's plans)
  bool approach = false;                // flying from where the vehicle was to the plan's first point
  int plan_number = 0;                  // 0: the plan dispatched first; k: the k-th re-plan
  bool surface_fix = false;             // at the surface in a PopUp: the plan's GPS fix
};

// The vehicle's position estimate moving farther between two EstimatedStates than it can fly: a correction (in
// DUNE, a GPS fix at the surface putting the dead-reckoned estimate right).
struct PositionJump {
  double t_s = 0.0;
  std::string man_id;
  double east_m = 0.0, north_m = 0.0;
  double distance_m() const;
};

class DispatchSession {
 public:
  enum class Status { WaitingForVehicle, Requested, Executing, Stopping, Completed, Failed, Stopped };

  explicit DispatchSession(DispatchConfig config);

  // Each returns the packets to send now (whole IMC packets).
  std::vector<std::vector<std::uint8_t>> start(double now_s);
  std::vector<std::vector<std::uint8_t>> on_packet(const imc::Packet& packet, double now_s);
  std::vector<std::vector<std::uint8_t>> on_time(double now_s);
  void on_disconnect(double now_s);

  Status status() const { return status_; }
  bool done() const { return status_ == Status::Completed || status_ == Status::Failed || status_ == Status::Stopped; }
  const std::string& reason() const { return reason_; }
  // Vehicle seconds from the plan loaded to its end (or the last packet, when stopped or failed while executing).
  double duration_s() const { return last_vehicle_t_ - loaded_vehicle_t_.value_or(last_vehicle_t_); }
  const std::vector<TrackSample>& track() const { return track_; }
  const std::vector<PositionJump>& position_jumps() const { return jumps_; }
  const std::optional<PlannedRoute>& route() const { return route_; }
  std::optional<std::uint16_t> vehicle_address() const { return vehicle_; }
  // Re-planning: why a re-plan is due (once per trigger), and the re-planned plan to send now (a START with a new
  // request id; the session then follows it). The route's frame stays the first plan's.
  // Triggers while a re-plan is being switched to wait for it to be flying; several at once are one request.
  std::optional<std::string> take_replan_request() {
    if (status_ == Status::Requested) return std::nullopt;
    return std::exchange(replan_request_, std::nullopt);
  }
  std::vector<std::vector<std::uint8_t>> switch_plan(imc::PlanSpecification plan, double now_s);
  int plan_number() const { return plan_number_; }
  // Lines for the operator since the last call (progress, maneuver changes, the outcome).
  std::vector<std::string> take_messages();

 private:
  std::vector<std::uint8_t> request(imc::PlanControlOp op, std::uint16_t id, bool with_plan) const;
  std::uint16_t stop_request_id() const { return static_cast<std::uint16_t>(config_.request_id + 1); }
  // The vehicle flies a plan of ours: executing, stopping, or switching to a re-plan.
  bool flying() const {
    return loaded_vehicle_t_ &&
           (status_ == Status::Executing || status_ == Status::Stopping || status_ == Status::Requested);
  }
  void request_replan(const std::string& why);
  void first_state(const imc::Packet& packet, const imc::EstimatedState& s,
                   std::vector<std::vector<std::uint8_t>>& out);
  void reply(const imc::PlanControl& pc, double vehicle_t);
  void plan_state(const imc::PlanControlState& s, double vehicle_t);
  void sample(const imc::EstimatedState& s, double vehicle_t);
  void finish(Status status, std::string reason);

  DispatchConfig config_;
  Status status_ = Status::WaitingForVehicle;
  std::string reason_;
  double started_s_ = 0.0, requested_s_ = 0.0, stop_sent_s_ = 0.0;
  std::string stop_reason_;  // why STOP was sent, the start of the reason once the vehicle answers
  std::optional<std::uint16_t> vehicle_;
  std::optional<PlannedRoute> route_;
  std::optional<double> loaded_vehicle_t_;
  double last_vehicle_t_ = 0.0;
  bool seen_executing_ = false;
  bool reached_first_point_ = false;
  std::string man_id_;
  double next_progress_t_ = 0.0;
  std::vector<TrackSample> track_;
  std::optional<generator::Point2> last_position_;
  std::vector<PositionJump> jumps_;
  std::vector<std::string> messages_;
  int plan_number_ = 0;
  std::optional<std::string> replan_request_;
  double uncertainty_m_ = 0.0;        // the 3-sigma of the model above at the last sample
  bool fixing_ = false;               // surfaced in the PopUp executing: the fix resets the 3-sigma when it ends
  bool asked_in_fix_ = false;         // a re-plan was asked for in this surface phase already
  bool deviation_requested_ = false;  // for the maneuver executing
};

const char* to_string(DispatchSession::Status status);

}  // namespace auvplan::cli
