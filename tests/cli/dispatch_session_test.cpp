// DispatchSession without a network: IMC packets in, the packets it sends and its outcome out.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "generator/imc/codec.hpp"
#include "planner/cli/dispatch_session.hpp"
#include "tests/cli/fake_vehicle.hpp"

namespace {

using namespace auvplan;
using cli::DispatchSession;
using Status = DispatchSession::Status;

constexpr std::uint16_t kVehicle = 0x001E;
constexpr double kDegree = std::numbers::pi / 180.0;

imc::Packet from_vehicle(imc::Message m, double t) {
  imc::Header h;
  h.timestamp = t;
  h.src = kVehicle;
  h.mgid = m.id();
  return {h, std::move(m)};
}

imc::EstimatedState at_home(double north_m = 0.0, double east_m = 0.0) {
  imc::EstimatedState s;
  s.lat = cli_test::FakeVehicle::kHomeLatDeg * kDegree;
  s.lon = cli_test::FakeVehicle::kHomeLonDeg * kDegree;
  s.x = static_cast<float>(north_m);
  s.y = static_cast<float>(east_m);
  s.depth = 5.0f;
  return s;
}

imc::PlanControl answer(imc::PlanControlType type, std::uint16_t request_id, const std::string& info) {
  imc::PlanControl pc;
  pc.type = type;
  pc.request_id = request_id;
  pc.plan_id = "fake_plan";
  pc.info = info;
  return pc;
}

imc::PlanControlState plan_state(imc::PlanState state, const std::string& man, imc::PlanOutcome outcome,
                                 const std::string& plan_id = "fake_plan") {
  imc::PlanControlState s;
  s.state = state;
  s.plan_id = plan_id;
  s.man_id = man;
  s.last_outcome = outcome;
  return s;
}

cli::DispatchConfig config() {
  cli::DispatchConfig c;
  c.plan = cli_test::small_plan();
  c.request_id = 42;
  return c;
}

// The session after the vehicle's first EstimatedState: the START it sent.
imc::Packet started(DispatchSession& s) {
  (void)s.start(0.0);
  const auto out = s.on_packet(from_vehicle(at_home(), 100.0), 0.1);
  REQUIRE(out.size() == 1);
  return imc::decode(out.front());
}

// Re-planning on: the 3-sigma from 5 m, growing 0.01 per m on legs and 0.02 elsewhere, 2 m after a fix.
cli::DispatchConfig replan_config(double cross_track_m) {
  cli::DispatchConfig c = config();
  c.replan = true;
  c.replan_cross_track_m = cross_track_m;
  c.initial_uncertainty_m = 5.0;
  c.growth_straight_per_m = 0.01;
  c.growth_turning_per_m = 0.02;
  c.fix_uncertainty_m = 2.0;
  return c;
}

// The plan accepted and maneuver 1, the 200 m leg north, flown to its end in 10 m steps at 1.2 m/s, `east_m` off its
// line: 7 m of 3-sigma there.
void fly_first_leg(DispatchSession& s, double east_m) {
  (void)started(s);
  (void)s.on_packet(from_vehicle(answer(imc::PlanControlType::Success, 42, "plan loaded"), 101.0), 0.2);
  (void)s.on_packet(from_vehicle(plan_state(imc::PlanState::Executing, "1", imc::PlanOutcome::None), 101.0), 0.2);
  for (int k = 0; k <= 20; ++k) (void)s.on_packet(from_vehicle(at_home(10.0 * k, east_m), 102.0 + 8.3 * k), 0.3);
}

}  // namespace

TEST_CASE("the START goes to the address the vehicle's EstimatedState came from, with the plan and the request id") {
  DispatchSession s(config());
  CHECK(s.start(0.0).empty());  // nothing before the vehicle is heard
  CHECK(s.status() == Status::WaitingForVehicle);
  const imc::Packet p = started(s);
  CHECK(p.header.dst == kVehicle);
  CHECK(p.header.src == cli::DispatchConfig{}.own_address);
  const auto* pc = p.message.get_if<imc::PlanControl>();
  REQUIRE(pc);
  CHECK(pc->type == imc::PlanControlType::Request);
  CHECK(pc->op == imc::PlanControlOp::Start);
  CHECK(pc->request_id == 42);
  CHECK(pc->plan_id == "fake_plan");
  CHECK(pc->flags == imc::PlanControlFlags::None);  // errors are not ignored unless asked
  REQUIRE(pc->arg.has_value());
  CHECK(*pc->arg->get_if<imc::PlanSpecification>() == cli_test::small_plan());
  CHECK(s.status() == Status::Requested);
}

TEST_CASE("--ignore-errors: the START carries FLG_IGNORE_ERRORS, the STOP does not") {
  cli::DispatchConfig c = config();
  c.ignore_errors = true;
  c.time_limit_s = 1.0;
  DispatchSession s(c);
  const imc::Packet start = started(s);
  CHECK(start.message.get_if<imc::PlanControl>()->flags == imc::PlanControlFlags::IgnoreErrors);
  const auto out = s.on_time(1.0);
  REQUIRE(out.size() == 1);
  const imc::Packet stop = imc::decode(out.front());
  CHECK(stop.message.get_if<imc::PlanControl>()->flags == imc::PlanControlFlags::None);
}

TEST_CASE("FAILURE with the request id: failed with the vehicle's reason; a reply to another request is not ours") {
  DispatchSession s(config());
  (void)started(s);
  (void)s.on_packet(from_vehicle(answer(imc::PlanControlType::Failure, 7, "not ours"), 100.2), 0.2);
  CHECK(s.status() == Status::Requested);
  (void)s.on_packet(from_vehicle(answer(imc::PlanControlType::Failure, 42, "maneuver depth beyond limits"), 100.3),
                    0.3);
  CHECK(s.status() == Status::Failed);
  CHECK(s.reason() == "the vehicle refused the plan: maneuver depth beyond limits");
}

TEST_CASE("completed only after the plan was seen executing: a READY with a previous plan's SUCCESS does not count") {
  DispatchSession s(config());
  (void)started(s);
  (void)s.on_packet(from_vehicle(answer(imc::PlanControlType::Success, 42, "plan loaded"), 101.0), 0.2);
  CHECK(s.status() == Status::Executing);
  (void)s.on_packet(from_vehicle(plan_state(imc::PlanState::Ready, "", imc::PlanOutcome::Success), 101.5), 0.3);
  CHECK(s.status() == Status::Executing);
  (void)s.on_packet(from_vehicle(plan_state(imc::PlanState::Executing, "1", imc::PlanOutcome::None), 102.0), 0.4);
  (void)s.on_packet(from_vehicle(at_home(50.0, 2.0), 103.0), 0.5);  // 2 m east of the northward leg
  (void)s.on_packet(from_vehicle(plan_state(imc::PlanState::Ready, "", imc::PlanOutcome::Success), 131.0), 0.6);
  CHECK(s.status() == Status::Completed);
  CHECK(s.duration_s() == doctest::Approx(30.0));
  REQUIRE(s.track().size() == 1);
  REQUIRE(s.track()[0].cross_track_m.has_value());
  CHECK(*s.track()[0].cross_track_m == doctest::Approx(2.0).epsilon(0.01));
  CHECK(s.track()[0].straight_leg);
  CHECK(s.track()[0].man_id == "1");
}

TEST_CASE("a position estimate that moves farther than the vehicle can fly is recorded as a jump") {
  DispatchSession s(config());
  (void)started(s);
  (void)s.on_packet(from_vehicle(answer(imc::PlanControlType::Success, 42, "plan loaded"), 101.0), 0.2);
  (void)s.on_packet(from_vehicle(plan_state(imc::PlanState::Executing, "1", imc::PlanOutcome::None), 102.0), 0.3);
  (void)s.on_packet(from_vehicle(at_home(10.0, 0.0), 103.0), 0.4);
  (void)s.on_packet(from_vehicle(at_home(11.2, 0.0), 104.0), 0.5);   // 1.2 m in 1 s: flown
  (void)s.on_packet(from_vehicle(at_home(11.3, 0.0), 104.05), 0.6);  // 0.1 m in 0.05 s: flown
  (void)s.on_packet(from_vehicle(at_home(51.3, 30.0), 104.1), 0.7);  // 50 m in 0.05 s: a correction
  REQUIRE(s.position_jumps().size() == 1);
  const cli::PositionJump& jump = s.position_jumps().front();
  CHECK(jump.distance_m() == doctest::Approx(50.0).epsilon(0.01));
  CHECK(jump.north_m == doctest::Approx(40.0).epsilon(0.01));
  CHECK(jump.east_m == doctest::Approx(30.0).epsilon(0.01));
  CHECK(jump.man_id == "1");
  CHECK(jump.t_s == doctest::Approx(3.1));
}

TEST_CASE("a plan that ends in failure, and a failure reported while executing") {
  DispatchSession s(config());
  (void)started(s);
  (void)s.on_packet(from_vehicle(answer(imc::PlanControlType::Success, 42, "plan loaded"), 101.0), 0.2);
  (void)s.on_packet(from_vehicle(plan_state(imc::PlanState::Executing, "2", imc::PlanOutcome::None), 102.0), 0.3);
  SUBCASE("the state ends with FAILURE") {
    (void)s.on_packet(from_vehicle(plan_state(imc::PlanState::Ready, "", imc::PlanOutcome::Failure), 103.0), 0.4);
    CHECK(s.status() == Status::Failed);
    CHECK(s.reason().find("in failure in maneuver 2") != std::string::npos);
  }
  SUBCASE("a PlanControl FAILURE of the plan") {
    (void)s.on_packet(from_vehicle(answer(imc::PlanControlType::Failure, 9, "maneuver timed out"), 103.0), 0.4);
    CHECK(s.status() == Status::Failed);
    CHECK(s.reason() == "the vehicle reports: maneuver timed out");
  }
}

TEST_CASE("the time limit sends STOP to a vehicle that has the plan, and nothing to one not heard yet") {
  cli::DispatchConfig c = config();
  c.time_limit_s = 5.0;
  SUBCASE("executing") {
    DispatchSession s(c);
    (void)started(s);
    (void)s.on_packet(from_vehicle(answer(imc::PlanControlType::Success, 42, "plan loaded"), 101.0), 0.2);
    CHECK(s.on_time(4.9).empty());
    const auto out = s.on_time(5.0);
    REQUIRE(out.size() == 1);
    const imc::Packet stop = imc::decode(out.front());
    const auto* pc = stop.message.get_if<imc::PlanControl>();
    REQUIRE(pc);
    CHECK(pc->op == imc::PlanControlOp::Stop);
    CHECK(pc->plan_id == "fake_plan");
    CHECK(pc->request_id == 43);
    CHECK(s.status() == Status::Stopping);
    // The vehicle still flies until it answers: its track goes on.
    const std::size_t samples = s.track().size();
    (void)s.on_packet(from_vehicle(at_home(10.0), 105.0), 5.1);
    CHECK(s.track().size() == samples + 1);
    SUBCASE("the vehicle confirms (DUNE: SUCCESS, then READY with last_outcome FAILURE)") {
      (void)s.on_packet(from_vehicle(answer(imc::PlanControlType::Success, 42, "not the stop's"), 105.1), 5.2);
      CHECK(s.status() == Status::Stopping);
      (void)s.on_packet(from_vehicle(answer(imc::PlanControlType::Success, 43, "OK"), 105.2), 5.3);
      CHECK(s.status() == Status::Stopped);
      CHECK(s.reason() == "the time limit of 5 s was reached; the vehicle stopped the plan");
      CHECK(s.on_packet(from_vehicle(plan_state(imc::PlanState::Ready, "", imc::PlanOutcome::Failure), 105.3), 5.4)
                .empty());
      CHECK(s.status() == Status::Stopped);
    }
    SUBCASE("the vehicle refuses to stop: failed, with its reason") {
      (void)s.on_packet(from_vehicle(answer(imc::PlanControlType::Failure, 43, "engine not ready"), 105.2), 5.3);
      CHECK(s.status() == Status::Failed);
      CHECK(s.reason() == "the time limit of 5 s was reached; the vehicle did not stop the plan: engine not ready");
    }
    SUBCASE("no answer: stopped after the stop timeout, saying so") {
      CHECK(s.on_time(9.9).empty());
      CHECK(s.status() == Status::Stopping);
      CHECK(s.on_time(10.0).empty());
      CHECK(s.status() == Status::Stopped);
      CHECK(s.reason() ==
            "the time limit of 5 s was reached; the vehicle was told to stop the plan and did not confirm in 5 s");
    }
    SUBCASE("the vehicle hangs up: stopped, saying so") {
      s.on_disconnect(5.5);
      CHECK(s.status() == Status::Stopped);
      CHECK(s.reason() ==
            "the time limit of 5 s was reached; the vehicle was told to stop the plan and closed the "
            "connection");
    }
  }
  SUBCASE("never heard: stopped, and no STOP to send") {
    DispatchSession s(c);
    (void)s.start(0.0);
    CHECK(s.on_time(4.0).empty());
    CHECK(s.status() == Status::WaitingForVehicle);
    CHECK(s.on_time(5.0).empty());
    CHECK(s.status() == Status::Stopped);
  }
}

TEST_CASE("no vehicle, no answer: failed with what was missing") {
  SUBCASE("no EstimatedState") {
    DispatchSession s(config());
    (void)s.start(0.0);
    (void)s.on_time(10.0);
    CHECK(s.status() == Status::Failed);
    CHECK(s.reason() == "no EstimatedState from the vehicle in 10 s");
  }
  SUBCASE("no reply to START") {
    DispatchSession s(config());
    (void)started(s);
    (void)s.on_time(30.0);
    CHECK(s.status() == Status::Requested);
    (void)s.on_time(30.2);
    CHECK(s.status() == Status::Failed);
    CHECK(s.reason() == "no answer to the plan's START in 30 s");
  }
}

TEST_CASE("a plan far from the vehicle is not sent") {
  cli::DispatchConfig c = config();
  c.plan = cli_test::small_plan(35000.0);
  DispatchSession s(c);
  (void)s.start(0.0);
  CHECK(s.on_packet(from_vehicle(at_home(), 100.0), 0.1).empty());
  CHECK(s.status() == Status::Failed);
  CHECK(s.reason().find("not near the vehicle") != std::string::npos);
  CHECK(s.reason().find("maneuver 1 (FollowPath)") != std::string::npos);
}

TEST_CASE("re-planning: a GPS fix beyond the flown 3-sigma and a survey leg off its line ask for a re-plan") {
  DispatchSession s(replan_config(8.0));
  fly_first_leg(s, 1.0);
  CHECK_FALSE(s.take_replan_request().has_value());
  SUBCASE("a jump of 6 m is within the 7 m flown with: no re-plan") {
    (void)s.on_packet(from_vehicle(at_home(200.0, 7.0), 268.0), 0.4);
    CHECK(s.position_jumps().size() == 1);
    CHECK_FALSE(s.take_replan_request().has_value());
  }
  SUBCASE("a jump of 20 m: a re-plan, once") {
    (void)s.on_packet(from_vehicle(at_home(220.0, 1.0), 268.0), 0.4);
    REQUIRE(s.position_jumps().size() == 1);
    const auto why = s.take_replan_request();
    REQUIRE(why.has_value());
    CHECK(why->find("a GPS fix in maneuver 1 moved the estimate 20.0 m, more than the 3-sigma of 7.0 m") == 0);
    CHECK_FALSE(s.take_replan_request().has_value());
  }
  SUBCASE("the leg 9 m off its line: a re-plan, once per maneuver") {
    (void)s.on_packet(from_vehicle(at_home(200.0, 9.0), 275.0), 0.4);  // 8 m in 7 s: flown, not a jump
    const auto why = s.take_replan_request();
    REQUIRE(why.has_value());
    CHECK(*why == "maneuver 1, a survey leg, is 9.0 m off its line (more than 8.0 m)");
    (void)s.on_packet(from_vehicle(at_home(200.0, 10.0), 276.0), 0.4);
    CHECK_FALSE(s.take_replan_request().has_value());
  }
}

TEST_CASE("switch_plan: a re-plan's START while executing; the old plan's end is not the outcome, the new one's is") {
  DispatchSession s(config());
  (void)started(s);
  (void)s.on_packet(from_vehicle(answer(imc::PlanControlType::Success, 42, "plan loaded"), 101.0), 0.2);
  (void)s.on_packet(from_vehicle(plan_state(imc::PlanState::Executing, "1", imc::PlanOutcome::None), 101.0), 0.2);
  imc::PlanSpecification next = cli_test::small_plan(50.0);
  next.plan_id = "fake_plan_r1";
  const auto out = s.switch_plan(next, 1.0);
  REQUIRE(out.size() == 1);
  const imc::Packet start = imc::decode(out.front());
  const auto* pc = start.message.get_if<imc::PlanControl>();
  REQUIRE(pc);
  CHECK(pc->op == imc::PlanControlOp::Start);
  CHECK(pc->request_id == 44);  // 43 is the first plan's STOP
  CHECK(pc->plan_id == "fake_plan_r1");
  CHECK(s.status() == Status::Requested);
  CHECK(s.plan_number() == 1);
  CHECK(s.switch_plan(next, 1.1).empty());  // one switch at a time
  // The vehicle flies on meanwhile: the track goes on.
  const std::size_t samples = s.track().size();
  (void)s.on_packet(from_vehicle(at_home(20.0), 110.0), 1.2);
  CHECK(s.track().size() == samples + 1);
  // DUNE: the old plan's state, then SUCCESS to the new START.
  (void)s.on_packet(from_vehicle(plan_state(imc::PlanState::Ready, "1", imc::PlanOutcome::Failure), 110.1), 1.3);
  CHECK(s.status() == Status::Requested);
  (void)s.on_packet(from_vehicle(answer(imc::PlanControlType::Success, 44, "plan loaded"), 110.2), 1.4);
  CHECK(s.status() == Status::Executing);
  CHECK(s.route()->maneuvers().size() == next.maneuvers.size());
  (void)s.on_packet(from_vehicle(plan_state(imc::PlanState::Ready, "1", imc::PlanOutcome::Failure), 110.3), 1.5);
  CHECK(s.status() == Status::Executing);  // the old plan's, before the new one is seen executing
  (void)s.on_packet(
      from_vehicle(plan_state(imc::PlanState::Executing, "1", imc::PlanOutcome::None, "fake_plan_r1"), 111.0), 1.6);
  (void)s.on_packet(from_vehicle(at_home(60.0), 140.0), 1.7);
  CHECK(s.track().back().plan_number == 1);
  (void)s.on_packet(
      from_vehicle(plan_state(imc::PlanState::Ready, "3", imc::PlanOutcome::Success, "fake_plan_r1"), 500.0), 1.8);
  CHECK(s.status() == Status::Completed);
  CHECK(s.duration_s() == doctest::Approx(399.0));  // from the first plan's loading
  SUBCASE("refused") {
    DispatchSession r(config());
    (void)started(r);
    (void)r.on_packet(from_vehicle(answer(imc::PlanControlType::Success, 42, "plan loaded"), 101.0), 0.2);
    (void)r.switch_plan(next, 1.0);
    (void)r.on_packet(from_vehicle(answer(imc::PlanControlType::Failure, 44, "busy"), 102.0), 1.1);
    CHECK(r.status() == Status::Failed);
    CHECK(r.reason() == "the vehicle refused the re-planned plan fake_plan_r1: busy");
  }
}

TEST_CASE(
    "re-planning: in a PopUp the 3-sigma flown with holds until it ends, though the depth wavers at the surface") {
  DispatchSession s(replan_config(0.0));
  fly_first_leg(s, 0.0);
  // The PopUp (maneuver 2) at the leg's end: surfaced, a wave takes it to 0.8 m, surfaced again, then the fix.
  (void)s.on_packet(from_vehicle(plan_state(imc::PlanState::Executing, "2", imc::PlanOutcome::None), 270.0), 0.4);
  for (const float depth : {0.0f, 0.8f, 0.1f}) {
    imc::EstimatedState e = at_home(200.0);
    e.depth = depth;
    (void)s.on_packet(from_vehicle(e, 271.0 + depth), 0.4);
  }
  CHECK(s.track().back().surface_fix);
  CHECK_FALSE(s.take_replan_request().has_value());
  imc::EstimatedState fixed = at_home(206.0);  // 6 m: within the 7 m flown with, beyond the fix's 2 m
  fixed.depth = 0.0f;
  (void)s.on_packet(from_vehicle(fixed, 271.2), 0.5);
  REQUIRE(s.position_jumps().size() == 1);
  CHECK_FALSE(s.take_replan_request().has_value());
}

TEST_CASE("re-planning: flying to the first point of a plan that starts with a survey leg is no deviation") {
  DispatchSession s(replan_config(8.0));
  (void)started(s);
  (void)s.on_packet(from_vehicle(answer(imc::PlanControlType::Success, 42, "plan loaded"), 101.0), 0.2);
  (void)s.on_packet(from_vehicle(plan_state(imc::PlanState::Executing, "1", imc::PlanOutcome::None), 101.0), 0.2);
  // 50 m east of the leg's first point, then 30 m: approaching, off the line but not yet on the leg.
  (void)s.on_packet(from_vehicle(at_home(0.0, 50.0), 102.0), 0.3);
  (void)s.on_packet(from_vehicle(at_home(0.0, 30.0), 120.0), 0.3);
  CHECK(s.track().back().approach);
  CHECK_FALSE(s.take_replan_request().has_value());
  // At the first point, then 9 m off the line: a deviation.
  (void)s.on_packet(from_vehicle(at_home(0.0, 2.0), 145.0), 0.4);
  CHECK_FALSE(s.track().back().approach);
  (void)s.on_packet(from_vehicle(at_home(50.0, 9.0), 190.0), 0.4);
  const auto why = s.take_replan_request();
  REQUIRE(why.has_value());
  CHECK(*why == "maneuver 1, a survey leg, is 9.0 m off its line (more than 8.0 m)");
}
