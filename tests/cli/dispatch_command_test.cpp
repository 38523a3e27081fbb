// auvplan dispatch against a fake vehicle on the loopback (tests/cli/fake_vehicle.hpp): completed, refused by the
// vehicle, stopped by --time-limit, no vehicle there, and plans auvplan refuses to send.
#include <doctest/doctest.h>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/cli/fake_vehicle.hpp"
#include "tests/cli/run_program.hpp"

namespace {

using auvplan::cli_test::FakeVehicle;
using auvplan::cli_test::PlanDir;
using auvplan::cli_test::run_auvplan;
using auvplan::cli_test::slurp;

std::string url(std::uint16_t port) {
  return "tcp://127.0.0.1:" + std::to_string(port);
}

// A port nothing listens on: bound, read back and closed again.
std::uint16_t closed_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  close(fd);
  return ntohs(a.sin_port);
}

}  // namespace

TEST_CASE(
    "dispatch: the vehicle accepts and flies the plan; the track, its cross-track error and duration are reported") {
  const auvplan::imc::PlanSpecification plan = auvplan::cli_test::small_plan();
  const PlanDir dir(plan, 10.0);
  const std::string out = dir.path + "/flown";
  FakeVehicle vehicle(FakeVehicle::Behaviour::Complete);
  const auto r = run_auvplan({"dispatch", dir.path, "--imc", url(vehicle.port()), "-o", out, "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "completed");
  CHECK(j["reason"] == "plan completed");
  // The fake flies 1 m to the left of every leg; its clock gives the duration.
  CHECK(j["cross_track_p95_m"].get<double>() == doctest::Approx(FakeVehicle::kLateralOffsetM).epsilon(0.02));
  CHECK(j["straight_legs_cross_track_p95_m"].get<double>() ==
        doctest::Approx(FakeVehicle::kLateralOffsetM).epsilon(0.02));
  CHECK(j["duration_s"].get<double>() == doctest::Approx(vehicle.flown_s()).epsilon(1e-6));
  CHECK(vehicle.flown_s() > 30.0);
  REQUIRE(vehicle.start_request().has_value());
  const auvplan::imc::PlanControl start = *vehicle.start_request();
  CHECK(start.plan_id == plan.plan_id);
  REQUIRE(start.arg.has_value());
  CHECK(*start.arg->get_if<auvplan::imc::PlanSpecification>() == plan);
  CHECK(j["track_file"] == out + "/flown_track.csv");
  const std::string csv = slurp(out + "/flown_track.csv");
  CHECK(csv.rfind("t_s,lat_deg,lon_deg,depth_m,maneuver,cross_track_m", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == j["samples"].get<int>() + 1);
  const auto geojson = nlohmann::json::parse(slurp(out + "/flown_track.geojson"));
  CHECK(geojson["features"].size() == 2);
  CHECK(r.err.find("maneuver 3 of 3 (FollowPath)") != std::string::npos);
  CHECK(j["position_jumps"].empty());  // the fake flies at 1.2 m/s
  // Per maneuver: the plan's times (200 m and 100 m at 1.2 m/s; the PopUp's 10 s hold and no way to go), the
  // flown times adding up to the whole.
  const auto& per = j["maneuvers_flown"];
  REQUIRE(per.size() == 3);
  CHECK(per[0]["id"] == "1");
  CHECK(per[1]["kind"] == "PopUp");
  CHECK(per[0]["planned_s"].get<double>() == doctest::Approx(200.0 / 1.2).epsilon(0.01));
  CHECK(per[1]["planned_s"].get<double>() == doctest::Approx(10.0).epsilon(0.05));  // a way of centimetres
  CHECK(per[2]["planned_s"].get<double>() == doctest::Approx(100.0 / 1.2).epsilon(0.01));
  CHECK(per[1]["cross_track_max_m"].is_null());
  double flown = 0.0;
  for (const auto& m : per) flown += m["flown_s"].get<double>();
  CHECK(flown + per[0]["started_s"].get<double>() == doctest::Approx(j["duration_s"].get<double>()).epsilon(1e-6));
}

TEST_CASE("dispatch: the vehicle refuses the plan; its reason is the error and the exit is 1") {
  const PlanDir dir(auvplan::cli_test::small_plan(), 10.0);
  FakeVehicle vehicle(FakeVehicle::Behaviour::Refuse, "maneuver has no incoming transition");
  const auto r = run_auvplan({"dispatch", dir.path, "--imc", url(vehicle.port()), "--json"});
  CHECK(r.exit_code == 1);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "failed");
  CHECK(j["reason"] == "the vehicle refused the plan: maneuver has no incoming transition");
  CHECK(r.err.find("maneuver has no incoming transition") != std::string::npos);
}

TEST_CASE("dispatch --time-limit: the wait ends, the vehicle is told to stop, status stopped") {
  const PlanDir dir(auvplan::cli_test::small_plan(), 10.0);
  FakeVehicle vehicle(FakeVehicle::Behaviour::RunUntilStopped);
  const auto r = run_auvplan({"dispatch", dir.path, "--imc", url(vehicle.port()), "--time-limit", "1", "--json"});
  CHECK(r.exit_code == 1);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "stopped");
  CHECK(j["reason"] == "the time limit of 1 s was reached; the vehicle stopped the plan");
  CHECK(j["wall_time_s"].get<double>() >= 1.0);
  CHECK(j["wall_time_s"].get<double>() < 5.0);
  CHECK(vehicle.received_stop());
}

TEST_CASE("dispatch to a port nobody listens on: a clear error, exit 1") {
  const PlanDir dir(auvplan::cli_test::small_plan(), 10.0);
  const std::uint16_t port = closed_port();
  const auto r = run_auvplan({"dispatch", dir.path, "--imc", url(port), "--json"});
  CHECK(r.exit_code == 1);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "failed");
  CHECK(j["reason"] == "cannot connect to " + url(port) + ": Connection refused");
}

TEST_CASE("dispatch checks the plan before sending: too deep for its limits, far from the vehicle") {
  SUBCASE("deeper than vehicle_limits.json allows: not sent, the vehicle never asked") {
    const PlanDir dir(auvplan::cli_test::small_plan(), 4.0);
    FakeVehicle vehicle(FakeVehicle::Behaviour::Complete);
    const auto r = run_auvplan({"dispatch", dir.path, "--imc", url(vehicle.port()), "--json"});
    CHECK(r.exit_code == 1);
    const auto reason = nlohmann::json::parse(r.out)["reason"].get<std::string>();
    CHECK(reason.find("not sent") != std::string::npos);
    CHECK(reason.find("depth 5 m is beyond the vehicle's limit of 4 m") != std::string::npos);
    CHECK_FALSE(vehicle.start_request().has_value());
  }
  SUBCASE("a plan 35 km from the vehicle") {
    const PlanDir dir(auvplan::cli_test::small_plan(35000.0), 10.0);
    FakeVehicle vehicle(FakeVehicle::Behaviour::Complete);
    const auto r = run_auvplan({"dispatch", dir.path, "--imc", url(vehicle.port()), "--json"});
    CHECK(r.exit_code == 1);
    const auto reason = nlohmann::json::parse(r.out)["reason"].get<std::string>();
    CHECK(reason.find("not near the vehicle") != std::string::npos);
    CHECK_FALSE(vehicle.start_request().has_value());
  }
}

TEST_CASE("dispatch of a directory without a plan, or a bad address: bad input, exit 2") {
  const std::string empty = (std::filesystem::temp_directory_path() / "auvplan-dispatch-empty").string();
  std::filesystem::create_directories(empty);
  const auto r = run_auvplan({"dispatch", empty, "--imc", "tcp://127.0.0.1:6006"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("vehicle_plan.imc: missing") != std::string::npos);
  const PlanDir dir(auvplan::cli_test::small_plan(), 10.0);
  const auto bad = run_auvplan({"dispatch", dir.path, "--imc", "udp://127.0.0.1:6002"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("--imc: \"udp://127.0.0.1:6002\": not a tcp:// address") != std::string::npos);
  std::filesystem::remove_all(empty);
}

namespace {

// `auvplan plan` of the WGS84 pentagon (docs/examples/lonlat-pentagon.json: 6 legs, GPS fixes) into a fresh directory.
struct PentagonPlan {
  PentagonPlan() {
    std::string pattern = (std::filesystem::temp_directory_path() / "auvplan-replan-XXXXXX").string();
    REQUIRE(mkdtemp(pattern.data()) != nullptr);
    dir = pattern;
    const auto r = run_auvplan({"plan", mission, "-o", dir, "--model-check", "0", "--time-limit", "10"});
    REQUIRE(r.exit_code == 0);
  }
  ~PentagonPlan() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
  PentagonPlan(const PentagonPlan&) = delete;
  PentagonPlan& operator=(const PentagonPlan&) = delete;
  const std::string mission = std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/lonlat-pentagon.json";
  std::string dir;
};

}  // namespace

TEST_CASE("dispatch --replan: a survey leg pushed off its line is re-planned, and what it missed is flown") {
  const PentagonPlan plan;
  SUBCASE("re-planning: the missed lane is flown again, the area imaged") {
    FakeVehicle vehicle(FakeVehicle::Behaviour::CompleteDrifting, "", 20000);
    const auto r = run_auvplan(
        {"dispatch", plan.dir, "--imc", url(vehicle.port()), "--replan", plan.mission, "--max-replans", "8", "--json"});
    CAPTURE(r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["status"] == "completed");
    const auto& replans = j["replans"];
    REQUIRE(!replans.empty());
    const auto off_line = std::find_if(replans.begin(), replans.end(), [](const nlohmann::json& x) {
      return x["trigger"].get<std::string>().find("off its line") != std::string::npos;
    });
    REQUIRE(off_line != replans.end());
    CHECK((*off_line)["sent"] == true);
    CHECK((*off_line)["legs"].get<int>() >= 1);
    CHECK((*off_line)["uncovered_m2"].get<double>() > 0.0);
    // Every re-plan sent reached the vehicle as a new START, with the plan's id and its number.
    const std::vector<auvplan::imc::PlanSpecification> switched = vehicle.switched_to();
    const auto sent = std::count_if(replans.begin(), replans.end(), [](const nlohmann::json& x) { return x["sent"]; });
    CHECK(static_cast<std::size_t>(sent) == switched.size());
    REQUIRE(!switched.empty());
    CHECK(switched.front().plan_id == "lonlat_pentagon_r1");
    CHECK(j["imaged_percent"].get<double>() > 99.9);
  }
  SUBCASE("without re-plans (--max-replans 0) the drift leaves a gap: the trigger is reported, nothing sent") {
    FakeVehicle vehicle(FakeVehicle::Behaviour::CompleteDrifting);
    const auto r = run_auvplan(
        {"dispatch", plan.dir, "--imc", url(vehicle.port()), "--replan", plan.mission, "--max-replans", "0", "--json"});
    CAPTURE(r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(vehicle.switched_to().empty());
    REQUIRE(!j["replans"].empty());
    for (const auto& x : j["replans"]) CHECK(x["sent"] == false);
    CHECK(j["imaged_percent"].get<double>() < 99.0);
  }
  SUBCASE("flown as planned: the area is imaged") {
    FakeVehicle vehicle(FakeVehicle::Behaviour::Complete);
    const auto r = run_auvplan(
        {"dispatch", plan.dir, "--imc", url(vehicle.port()), "--replan", plan.mission, "--max-replans", "0", "--json"});
    CAPTURE(r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["replans"].empty());
    CHECK(j["imaged_percent"].get<double>() > 99.9);
  }
  SUBCASE("a mission that is not the plan's, or has no WGS84 origin: bad input, nothing sent") {
    FakeVehicle vehicle(FakeVehicle::Behaviour::Complete);
    auto other = nlohmann::json::parse(slurp(plan.mission));
    other["name"] = "another_pentagon";
    const std::string other_file = plan.dir + "/another.json";
    std::ofstream(other_file) << other.dump();
    const auto r = run_auvplan({"dispatch", plan.dir, "--imc", url(vehicle.port()), "--replan", other_file});
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("not the mission of") != std::string::npos);
    const auto local = run_auvplan({"dispatch", plan.dir, "--imc", url(vehicle.port()), "--replan",
                                    std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/thesis-12.5m-gps.json"});
    CHECK(local.exit_code == 2);
    CHECK(local.err.find("--replan needs a mission with a WGS84 origin") != std::string::npos);
    CHECK_FALSE(vehicle.start_request().has_value());
  }
}
