// The codec against bytes DUNE produced (tests/generator/imc/data/README.md: the simulated LAUV lauv-xplore-1, captured from
// its TCP stream and its log): every packet decodes to the values DUNE reported, and re-encodes to exactly DUNE's
// bytes, header and CRC included.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "generator/imc/codec.hpp"
#include "generator/imc/plan_check.hpp"
#include "sample_messages.hpp"
#include "tests/generator/imc/captured_packets.hpp"

namespace auvplan::imc {
namespace {

using testing::Bytes;

Bytes data(const std::string& name) { return testing::captured(name); }

constexpr std::uint16_t kDune = 0x001E;  // lauv-xplore-1's IMC address
constexpr double kHomeLat = 41.1850 * testing::kRad, kHomeLon = -8.7062 * testing::kRad;

// Decoded, and encoded back to the very same bytes.
Packet from_dune(const std::string& name) {
  const Bytes bytes = data(name);
  const Packet p = decode(bytes);
  CHECK(encode(p.message, p.header) == bytes);
  CHECK(p.header.src == kDune);
  CHECK(p.header.timestamp > 1.79e9);  // December 2026, in seconds since 1970
  return p;
}

TEST_CASE("DUNE's Announce: the vehicle's name, type, home and services") {
  const Packet p = from_dune("dune-announce.imc");
  const auto* a = p.message.get_if<Announce>();
  REQUIRE(a != nullptr);
  CHECK(a->sys_name == "lauv-xplore-1");
  CHECK(a->sys_type == SystemType::Uuv);
  CHECK(a->lat == doctest::Approx(kHomeLat).epsilon(1e-5));
  CHECK(a->lon == doctest::Approx(kHomeLon).epsilon(1e-5));
  CHECK(a->services.find("imc+udp://127.0.0.1:6002/") != std::string::npos);
  CHECK(a->services.find("imc+info://0.0.0.0/version/5.4.31") != std::string::npos);
}

TEST_CASE("DUNE's Heartbeat: an empty payload") {
  const Packet p = from_dune("dune-heartbeat.imc");
  CHECK(p.message == Message(Heartbeat{}));
  CHECK(p.header.size == 0);
  CHECK(p.header.dst == kNullAddress);
}

TEST_CASE("DUNE's EstimatedState while flying auvplan's plan: depth 25 m at 1.2 m/s, radians, metres from home") {
  const Packet p = from_dune("dune-estimated-state-diving.imc");
  const auto* e = p.message.get_if<EstimatedState>();
  REQUIRE(e != nullptr);
  CHECK(e->lat == doctest::Approx(kHomeLat).epsilon(1e-5));  // the reference; the position is x, y from it
  CHECK(e->lon == doctest::Approx(kHomeLon).epsilon(1e-5));
  CHECK(e->depth == doctest::Approx(25.0).epsilon(1e-3));  // lonlat_pentagon's survey depth
  CHECK(e->u == doctest::Approx(1.2).epsilon(1e-2));       // its survey speed
  CHECK(e->alt == -1.0f);                                  // no altitude in this simulation
  CHECK(std::abs(e->psi) <= 3.1416f);
  CHECK(std::hypot(e->x, e->y) > 100.0f);  // under way towards the area, south-west of home
}

TEST_CASE("DUNE's PlanControlState, idle and executing auvplan's plan") {
  const Packet idle = from_dune("dune-plan-control-state-ready.imc");
  const auto* ready = idle.message.get_if<PlanControlState>();
  REQUIRE(ready != nullptr);
  CHECK(ready->state == PlanState::Ready);
  CHECK(ready->plan_id.empty());
  CHECK(ready->man_type == 0xFFFF);
  CHECK(ready->plan_progress == -1.0f);
  const Packet flying = from_dune("dune-plan-control-state-executing.imc");
  const auto* executing = flying.message.get_if<PlanControlState>();
  REQUIRE(executing != nullptr);
  CHECK(executing->state == PlanState::Executing);
  CHECK(executing->plan_id == "lonlat_pentagon");
  CHECK(executing->man_id == "1");
  CHECK(executing->man_type == FollowPath::kId);
  CHECK(executing->plan_eta == 2980);
  CHECK(executing->plan_progress > 0.0f);
}

TEST_CASE("DUNE's answers to PlanControl START: a failure with its reason, a success with its statistics") {
  const Packet failed = from_dune("dune-plan-control-failure-undefined-plan.imc");
  const auto* f = failed.message.get_if<PlanControl>();
  REQUIRE(f != nullptr);
  CHECK(f->type == PlanControlType::Failure);
  CHECK(f->op == PlanControlOp::Start);
  CHECK(f->request_id == 18);
  CHECK(f->plan_id == "no_such_plan");
  CHECK(f->info == "undefined plan");
  CHECK_FALSE(f->arg.has_value());
  CHECK(failed.header.dst == 0x4001);  // the requester
  const Packet loaded = from_dune("dune-plan-control-success-plan-loaded.imc");
  const auto* s = loaded.message.get_if<PlanControl>();
  REQUIRE(s != nullptr);
  CHECK(s->type == PlanControlType::Success);
  CHECK(s->request_id == 17);
  CHECK(s->plan_id == "lonlat_pentagon");
  CHECK(s->info == "plan loaded");
  REQUIRE(s->arg.has_value());
  const auto* stats = s->arg->get_if<PlanStatistics>();
  REQUIRE(stats != nullptr);
  CHECK(stats->type == StatisticsType::PrePlan);
  CHECK(stats->durations.rfind("Total=2980.2,Execution=2980.2,", 0) == 0);
}

TEST_CASE("what DUNE understood of auvplan's plan: every maneuver sent is a maneuver in its statistics") {
  const Packet sent = decode(data("auvplan-start-lonlat-pentagon.imc"));
  CHECK(sent.header.src == 0x4001);
  CHECK(sent.header.dst == kDune);
  const auto* start = sent.message.get_if<PlanControl>();
  REQUIRE(start != nullptr);
  CHECK(start->request_id == 17);
  const auto* plan = start->arg->get_if<PlanSpecification>();
  REQUIRE(plan != nullptr);
  CHECK(plan->plan_id == "lonlat_pentagon");
  const Packet reply = from_dune("dune-plan-control-success-plan-loaded.imc");
  const std::string durations = reply.message.get_if<PlanControl>()->arg->get_if<PlanStatistics>()->durations;
  REQUIRE(plan->maneuvers.size() == 15);
  for (const PlanManeuver& m : plan->maneuvers) {
    const std::string key = "Maneuver " + m.maneuver_id + "=";
    CHECK(durations.find(key) != std::string::npos);
  }
  CHECK(durations.find("Maneuver 16=") == std::string::npos);
  // And it passes auvplan's own checks for that vehicle (105 m, within 5 km of home).
  PlanLimits lauv;
  lauv.max_depth_m = 105.0;
  lauv.home = PlanLimits::Home{kHomeLat, kHomeLon, 5000.0};
  CHECK(check_plan(*plan, lauv).empty());
}

TEST_CASE("DUNE's packets back to back are a stream that splits into the same packets") {
  Bytes stream;
  std::vector<std::size_t> sizes;
  for (const char* name : {"dune-announce.imc", "dune-heartbeat.imc", "dune-estimated-state-diving.imc",
                           "dune-plan-control-success-plan-loaded.imc"}) {
    const Bytes b = data(name);
    stream.insert(stream.end(), b.begin(), b.end());
    sizes.push_back(b.size());
  }
  const std::vector<Frame> frames = split_frames(stream);
  REQUIRE(frames.size() == sizes.size());
  for (std::size_t i = 0; i < frames.size(); ++i) CHECK(frames[i].length == sizes[i]);
  CHECK(frames[2].header.mgid == EstimatedState::kId);
}

}  // namespace
}  // namespace auvplan::imc
