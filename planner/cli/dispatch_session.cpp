#include "planner/cli/dispatch_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

namespace auvplan::cli {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
// The vehicle has reached the plan's first point when this close: before, it flies there from where it was.
constexpr double kReachedM = 10.0;
// A move between two estimates beyond this and what the vehicle flies in the time between (at 3 m/s, above any
// AUV's speed) is a jump of the estimate, not the vehicle's motion.
constexpr double kJumpM = 3.0;
constexpr double kFastestMps = 3.0;
// Shallower than this in a PopUp: at the surface, where the plan takes its GPS fix.
constexpr double kSurfaceM = 0.5;

std::string format(const char* pattern, auto... values) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

}  // namespace

double PositionJump::distance_m() const {
  return std::hypot(east_m, north_m);
}

const char* to_string(DispatchSession::Status status) {
  switch (status) {
    case DispatchSession::Status::WaitingForVehicle:
      return "waiting";
    case DispatchSession::Status::Requested:
      return "requested";
    case DispatchSession::Status::Executing:
      return "executing";
    case DispatchSession::Status::Stopping:
      return "stopping";
    case DispatchSession::Status::Completed:
      return "completed";
    case DispatchSession::Status::Failed:
      return "failed";
    case DispatchSession::Status::Stopped:
      return "stopped";
  }
  return "unknown";
}

DispatchSession::DispatchSession(DispatchConfig config) : config_(std::move(config)) {}

std::vector<std::string> DispatchSession::take_messages() {
  return std::exchange(messages_, {});
}

void DispatchSession::finish(Status status, std::string reason) {
  status_ = status;
  reason_ = std::move(reason);
  messages_.push_back(std::string(to_string(status)) + (reason_.empty() ? "" : ": " + reason_));
}

std::vector<std::uint8_t> DispatchSession::request(imc::PlanControlOp op, std::uint16_t id, bool with_plan) const {
  imc::PlanControl pc;
  pc.type = imc::PlanControlType::Request;
  pc.op = op;
  pc.request_id = id;
  pc.plan_id = config_.plan.plan_id;
  if (with_plan) pc.arg = imc::Message(config_.plan);
  if (op == imc::PlanControlOp::Start && config_.ignore_errors) pc.flags = imc::PlanControlFlags::IgnoreErrors;
  imc::Header h;
  h.src = config_.own_address;
  h.src_ent = imc::kNullEntity;
  h.dst = *vehicle_;
  h.dst_ent = imc::kNullEntity;
  return imc::encode(pc, h);
}

std::vector<std::vector<std::uint8_t>> DispatchSession::start(double now_s) {
  started_s_ = now_s;
  messages_.push_back("waiting for the vehicle's EstimatedState");
  return {};
}

void DispatchSession::first_state(const imc::Packet& packet, const imc::EstimatedState& s,
                                  std::vector<std::vector<std::uint8_t>>& out) {
  vehicle_ = packet.header.src;
  route_.emplace(config_.plan, generator::GeoOrigin{s.lat / kDegree, s.lon / kDegree});
  // Where the vehicle is: a plan far from it is the wrong place, or degrees given as radians.
  const generator::LonLat here = generator::to_geographic(route_->origin(), route_->local(s.lat, s.lon, s.x, s.y));
  imc::PlanLimits near_vehicle;
  near_vehicle.max_depth_m = 1e9;  // depths were checked against the vehicle's limits before connecting
  near_vehicle.home =
      imc::PlanLimits::Home{here.lat_deg * kDegree, here.lon_deg * kDegree, config_.max_distance_from_vehicle_m};
  const std::vector<imc::PlanIssue> issues = imc::check_plan(config_.plan, near_vehicle);
  if (!issues.empty()) {
    finish(Status::Failed, "not sent: the plan is not near the vehicle (" +
                               format("%.6f, %.6f", here.lat_deg, here.lon_deg) + "): " + issues.front().where + " " +
                               issues.front().what);
    return;
  }
  messages_.push_back(format("vehicle 0x%04X at %.6f, %.6f; sending plan %s (%zu maneuvers)", *vehicle_, here.lat_deg,
                             here.lon_deg, config_.plan.plan_id.c_str(), config_.plan.maneuvers.size()));
  out.push_back(request(imc::PlanControlOp::Start, config_.request_id, true));
  status_ = Status::Requested;
}

void DispatchSession::reply(const imc::PlanControl& pc, double vehicle_t) {
  if (pc.type == imc::PlanControlType::Request) return;
  if (status_ == Status::Stopping) {
    if (pc.request_id != stop_request_id()) return;
    last_vehicle_t_ = vehicle_t;
    if (pc.type == imc::PlanControlType::Success) {
      finish(Status::Stopped, stop_reason_ + "; the vehicle stopped the plan");
    } else if (pc.type == imc::PlanControlType::Failure) {
      finish(Status::Failed, stop_reason_ + "; the vehicle did not stop the plan: " + pc.info);
    }
    return;
  }
  if (status_ == Status::Requested && pc.request_id == config_.request_id && loaded_vehicle_t_) {
    // The answer to a re-plan's START: the vehicle flies the new plan from here on.
    if (pc.type == imc::PlanControlType::Success) {
      status_ = Status::Executing;
      route_.emplace(config_.plan, route_->origin());
      man_id_.clear();
      seen_executing_ = false;
      reached_first_point_ = false;
      messages_.push_back(format("the vehicle accepted re-plan %d (%s, %zu maneuvers): ", plan_number_,
                                 config_.plan.plan_id.c_str(), config_.plan.maneuvers.size()) +
                          pc.info);
    } else if (pc.type == imc::PlanControlType::Failure) {
      finish(Status::Failed, "the vehicle refused the re-planned plan " + config_.plan.plan_id + ": " + pc.info);
    }
    return;
  }
  if (status_ == Status::Requested && pc.request_id == config_.request_id) {
    if (pc.type == imc::PlanControlType::Success) {
      loaded_vehicle_t_ = vehicle_t;
      last_vehicle_t_ = vehicle_t;
      status_ = Status::Executing;
      next_progress_t_ = vehicle_t;
      messages_.push_back("the vehicle accepted the plan: " + pc.info);
    } else if (pc.type == imc::PlanControlType::Failure) {
      finish(Status::Failed, "the vehicle refused the plan: " + pc.info);
    }
    return;
  }
  // A failure the plan supervisor reports while executing (e.g. a maneuver that timed out).
  if (status_ == Status::Executing && pc.type == imc::PlanControlType::Failure && pc.plan_id == config_.plan.plan_id) {
    finish(Status::Failed, "the vehicle reports: " + pc.info);
  }
}

void DispatchSession::plan_state(const imc::PlanControlState& s, double vehicle_t) {
  if (status_ != Status::Executing) return;
  const bool ours = s.plan_id == config_.plan.plan_id;
  if (s.state == imc::PlanState::Executing && ours) {
    seen_executing_ = true;
    if (s.man_id != man_id_) {
      man_id_ = s.man_id;
      deviation_requested_ = false;
      const auto i = route_->index_of(man_id_);
      messages_.push_back(format("[%7.1f s] maneuver %s of %zu (%s)", vehicle_t - *loaded_vehicle_t_, man_id_.c_str(),
                                 route_->maneuvers().size(),
                                 i ? route_->maneuvers()[*i].kind.c_str() : "not in the plan"));
    }
    return;
  }
  if (!seen_executing_) return;  // the state before ours started (a previous plan's outcome)
  last_vehicle_t_ = vehicle_t;
  if (s.last_outcome == imc::PlanOutcome::Success && ours) {
    finish(Status::Completed, "plan completed");
  } else {
    finish(Status::Failed,
           "the plan ended " +
               std::string(s.last_outcome == imc::PlanOutcome::Failure ? "in failure" : "without success") +
               " in maneuver " + man_id_ + " (PlanControlState " + (ours ? "" : "of plan " + s.plan_id + " ") +
               (s.state == imc::PlanState::Blocked ? "BLOCKED" : "READY") + ")");
  }
}

void DispatchSession::sample(const imc::EstimatedState& s, double vehicle_t) {
  // While stopping or switching to a re-plan the vehicle still flies the plan: its track goes on.
  if (!flying()) return;
  last_vehicle_t_ = vehicle_t;
  const generator::Point2 p = route_->local(s.lat, s.lon, s.x, s.y);
  const generator::LonLat g = generator::to_geographic(route_->origin(), p);
  TrackSample t;
  t.t_s = vehicle_t - *loaded_vehicle_t_;
  double step_m = 0.0;  // flown since the last sample (no jump)
  if (last_position_ && !track_.empty()) {
    const double dt = std::max(0.0, t.t_s - track_.back().t_s);
    const PositionJump jump{t.t_s, man_id_, p.x_m - last_position_->x_m, p.y_m - last_position_->y_m};
    if (jump.distance_m() > kJumpM + kFastestMps * dt) {
      jumps_.push_back(jump);
      messages_.push_back(
          format("[%7.1f s] maneuver %s: the vehicle's position estimate moved %.1f m (east %.1f, "
                 "north %.1f) in %.2f s: a correction (a GPS fix?)",
                 t.t_s, man_id_.c_str(), jump.distance_m(), jump.east_m, jump.north_m, dt));
      // At the surface the 3-sigma still is the one flown with before it (reset when the surface phase ends).
      if (config_.replan && jump.distance_m() > uncertainty_m_ && !(fixing_ && asked_in_fix_)) {
        asked_in_fix_ = fixing_;
        request_replan(
            format("a GPS fix in maneuver %s moved the estimate %.1f m, more than the 3-sigma of %.1f m "
                   "flown with before it",
                   man_id_.c_str(), jump.distance_m(), uncertainty_m_));
      }
      if (!fixing_) uncertainty_m_ = config_.fix_uncertainty_m;
    } else {
      step_m = jump.distance_m();
    }
  } else {
    uncertainty_m_ = config_.initial_uncertainty_m;
  }
  last_position_ = p;
  t.lat_deg = g.lat_deg;
  t.lon_deg = g.lon_deg;
  t.depth_m = s.depth;
  t.man_id = man_id_;
  t.plan_number = plan_number_;
  const auto i = route_->index_of(man_id_);
  if (i && route_->maneuvers()[*i].follows_path) {
    const RouteManeuver& m = route_->maneuvers()[*i];
    const RouteFix fix = route_->locate(*i, p);
    t.cross_track_m = fix.cross_track_m;
    t.straight_leg = m.straight_level_leg;
    if (*i == 0 && !reached_first_point_) {
      const double d = std::hypot(p.x_m - m.points.front().x_m, p.y_m - m.points.front().y_m);
      reached_first_point_ = d < kReachedM;
      t.approach = !reached_first_point_;
    }
    // Off the line on the way to the plan's first point is no deviation (after a re-plan, too).
    if (config_.replan && config_.replan_cross_track_m > 0.0 && m.straight_level_leg && !t.approach &&
        !deviation_requested_ && std::abs(fix.cross_track_m) > config_.replan_cross_track_m &&
        status_ == Status::Executing) {
      deviation_requested_ = true;
      request_replan(format("maneuver %s, a survey leg, is %.1f m off its line (more than %.1f m)", man_id_.c_str(),
                            std::abs(fix.cross_track_m), config_.replan_cross_track_m));
    }
    if (vehicle_t >= next_progress_t_) {
      next_progress_t_ = vehicle_t + config_.progress_interval_s;
      messages_.push_back(
          format("[%7.1f s] maneuver %s: %.0f m to go in it, %.0f m in the plan; cross-track %.1f m%s; "
                 "depth %.1f m",
                 t.t_s, man_id_.c_str(), fix.to_go_m, route_->plan_to_go_m(*i, p), fix.cross_track_m,
                 t.approach ? " (approaching the first point)" : "", t.depth_m));
    }
  }
  const bool in_popup = i && route_->maneuvers()[*i].kind == "PopUp";
  t.surface_fix = in_popup && t.depth_m < kSurfaceM;
  // The fix is taken when the PopUp ends (at the surface the depth wavers; the correction may come at any time in it).
  if (in_popup) {
    fixing_ = fixing_ || t.surface_fix;
  } else {
    if (std::exchange(fixing_, false)) {  // the fix is taken
      uncertainty_m_ = config_.fix_uncertainty_m;
      asked_in_fix_ = false;
    }
    uncertainty_m_ += step_m * (t.straight_leg ? config_.growth_straight_per_m : config_.growth_turning_per_m);
  }
  track_.push_back(std::move(t));
}

std::vector<std::vector<std::uint8_t>> DispatchSession::on_packet(const imc::Packet& packet, double now_s) {
  std::vector<std::vector<std::uint8_t>> out;
  if (done() || packet.header.src == config_.own_address) return out;
  const double vehicle_t = packet.header.timestamp;
  if (!vehicle_) {
    if (const auto* s = packet.message.get_if<imc::EstimatedState>()) first_state(packet, *s, out);
    if (status_ == Status::Requested) requested_s_ = now_s;
    return out;
  }
  if (packet.header.src != *vehicle_) return out;  // another system on the same link
  if (const auto* pc = packet.message.get_if<imc::PlanControl>()) reply(*pc, vehicle_t);
  if (const auto* s = packet.message.get_if<imc::PlanControlState>()) plan_state(*s, vehicle_t);
  if (const auto* s = packet.message.get_if<imc::EstimatedState>()) sample(*s, vehicle_t);
  return out;
}

void DispatchSession::request_replan(const std::string& why) {
  replan_request_ = replan_request_ ? *replan_request_ + "; " + why : why;
}

std::vector<std::vector<std::uint8_t>> DispatchSession::switch_plan(imc::PlanSpecification plan, double now_s) {
  if (status_ != Status::Executing) return {};  // stopping, switching already, or done: nothing to switch
  config_.plan = std::move(plan);
  config_.request_id = static_cast<std::uint16_t>(config_.request_id + 2);  // + 1 is its STOP's
  status_ = Status::Requested;
  requested_s_ = now_s;
  ++plan_number_;
  messages_.push_back(format("sending re-plan %d: %s (%zu maneuvers)", plan_number_, config_.plan.plan_id.c_str(),
                             config_.plan.maneuvers.size()));
  return {request(imc::PlanControlOp::Start, config_.request_id, true)};
}

std::vector<std::vector<std::uint8_t>> DispatchSession::on_time(double now_s) {
  std::vector<std::vector<std::uint8_t>> out;
  if (done()) return out;
  if (status_ == Status::Stopping) {
    if (now_s - stop_sent_s_ >= config_.stop_timeout_s) {
      finish(Status::Stopped,
             stop_reason_ +
                 format("; the vehicle was told to stop the plan and did not confirm in %g s", config_.stop_timeout_s));
    }
    return out;
  }
  if (config_.time_limit_s > 0.0 && now_s - started_s_ >= config_.time_limit_s) {
    const std::string limit_reached = format("the time limit of %g s was reached", config_.time_limit_s);
    // Only a vehicle that has the plan (or may have it) is told to stop it.
    if (status_ == Status::Requested || status_ == Status::Executing) {
      out.push_back(request(imc::PlanControlOp::Stop, stop_request_id(), false));
      status_ = Status::Stopping;
      stop_sent_s_ = now_s;
      stop_reason_ = limit_reached;
      messages_.push_back(limit_reached + "; STOP sent to the vehicle");
    } else {
      finish(Status::Stopped, limit_reached);
    }
    return out;
  }
  if (status_ == Status::WaitingForVehicle && now_s - started_s_ >= config_.vehicle_timeout_s) {
    finish(Status::Failed, format("no EstimatedState from the vehicle in %g s", config_.vehicle_timeout_s));
  } else if (status_ == Status::Requested && now_s - requested_s_ >= config_.answer_timeout_s) {
    finish(Status::Failed, format("no answer to the plan's START in %g s", config_.answer_timeout_s));
  }
  return out;
}

void DispatchSession::on_disconnect(double) {
  if (status_ == Status::Stopping) {
    finish(Status::Stopped, stop_reason_ + "; the vehicle was told to stop the plan and closed the connection");
  } else if (!done())
    finish(Status::Failed, std::string("the vehicle closed the connection while ") + to_string(status_));
}

}  // namespace auvplan::cli
