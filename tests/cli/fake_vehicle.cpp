#include "tests/cli/fake_vehicle.hpp"

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "generator/imc/codec.hpp"
#include "generator/imc/plan_limits_json.hpp"
#include "generator/imc/stream_reader.hpp"

namespace auvplan::cli_test {

class FakeLink {
 public:
  explicit FakeLink(int fd) : fd_(fd) {}
  ~FakeLink() { close(fd_); }
  FakeLink(const FakeLink&) = delete;
  FakeLink& operator=(const FakeLink&) = delete;

  void send(const imc::Message& m, double t) {
    imc::Header h;
    h.timestamp = t;
    h.src = FakeVehicle::kAddress;
    h.src_ent = 0;
    const std::vector<std::uint8_t> bytes = imc::encode(m, h);
    if (::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL) < 0) open_ = false;
  }
  // What arrived within timeout_ms.
  std::vector<imc::Packet> receive(int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) <= 0) return {};
    std::uint8_t chunk[65536];
    const ssize_t n = recv(fd_, chunk, sizeof chunk, 0);
    if (n <= 0) {
      open_ = false;
      return {};
    }
    return reader_.feed(std::span<const std::uint8_t>(chunk, static_cast<std::size_t>(n)));
  }
  bool open() const { return open_; }

 private:
  int fd_;
  bool open_ = true;
  imc::StreamReader reader_;
};

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kSpeedMps = 1.2;            // the fake flies the plan's legs at this speed
constexpr double kEarthRadiusM = 6371008.8;  // small offsets in radians, as small_plan places its points

imc::EstimatedState state_at(double lat, double lon, double north, double east, double depth) {
  imc::EstimatedState s;
  s.lat = lat;
  s.lon = lon;
  s.x = static_cast<float>(north);
  s.y = static_cast<float>(east);
  s.depth = static_cast<float>(depth);
  s.u = 1.2f;
  return s;
}

imc::PlanControlState executing(const std::string& plan_id, const std::string& man_id) {
  imc::PlanControlState s;
  s.state = imc::PlanState::Executing;
  s.plan_id = plan_id;
  s.man_id = man_id;
  return s;
}

}  // namespace

FakeVehicle::FakeVehicle(Behaviour behaviour, std::string refusal, int hold_for_start_ms)
    : behaviour_(behaviour), refusal_(std::move(refusal)), hold_for_start_ms_(hold_for_start_ms) {
  listener_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listener_ < 0) throw std::runtime_error("fake vehicle: socket failed");
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (bind(listener_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || listen(listener_, 1) != 0 ||
      getsockname(listener_, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    close(listener_);
    throw std::runtime_error("fake vehicle: bind/listen failed");
  }
  port_ = ntohs(a.sin_port);
  thread_ = std::thread([this] { serve(); });
}

FakeVehicle::~FakeVehicle() {
  closing_ = true;
  thread_.join();
  close(listener_);
}

std::vector<imc::PlanSpecification> FakeVehicle::switched_to() const {
  std::lock_guard lock(mutex_);
  return switched_to_;
}

std::optional<imc::PlanControl> FakeVehicle::start_request() const {
  std::lock_guard lock(mutex_);
  return start_;
}

std::optional<imc::PlanControl> FakeVehicle::fly(FakeLink& link, const imc::PlanSpecification& plan, bool first_plan,
                                                 double& t) {
  std::optional<imc::PlanControl> next;
  // A START that came while flying (checked at every sample, as the plan engine would take it at once).
  const auto start_came = [&](int timeout_ms = 0) {
    for (const imc::Packet& packet : link.receive(timeout_ms)) {
      const auto* pc = packet.message.get_if<imc::PlanControl>();
      if (pc && pc->type == imc::PlanControlType::Request && pc->op == imc::PlanControlOp::Start &&
          packet.header.dst == kAddress) {
        next = *pc;
      }
    }
    return next.has_value() || !link.open();
  };
  const auto hold = [&] {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(hold_for_start_ms_);
    while (std::chrono::steady_clock::now() < until) {
      if (start_came(20)) return true;
    }
    return false;
  };
  int straight_legs = 0;
  double last_lat = kHomeLatDeg * kDegree, last_lon = kHomeLonDeg * kDegree;
  for (const imc::PlanManeuver& m : plan.maneuvers) {
    link.send(executing(plan.plan_id, m.maneuver_id), t);
    if (const auto* f = m.data.has_value() ? m.data->get_if<imc::FollowPath>() : nullptr) {
      const bool straight = f->points.size() == 2 && f->points[0].z == f->points[1].z;
      straight_legs += straight ? 1 : 0;
      // The drifting vehicle is pushed off the second survey leg of the first plan (a current it cannot hold).
      const double drift =
          behaviour_ == Behaviour::CompleteDrifting && first_plan && straight && straight_legs == 2 ? kDriftM : 0.0;
      for (std::size_t k = 1; k < f->points.size(); ++k) {
        const imc::PathPoint &a = f->points[k - 1], &b = f->points[k];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        const int steps = std::max(1, static_cast<int>(len / 10.0));
        for (int s = 0; s <= steps; ++s) {
          const double u = static_cast<double>(s) / steps;
          // 1 m to the left of the direction of travel (x north, y east), and the drift to the right.
          const double left = kLateralOffsetM - drift * std::sin(std::numbers::pi * u);
          const double north = a.x + u * (b.x - a.x) + left * (b.y - a.y) / len;
          const double east = a.y + u * (b.y - a.y) - left * (b.x - a.x) / len;
          link.send(state_at(f->lat, f->lon, north, east, f->z + a.z), t += s == 0 ? 1.0 : len / steps / kSpeedMps);
          last_lat = f->lat + north / kEarthRadiusM;
          last_lon = f->lon + east / (kEarthRadiusM * std::cos(f->lat));
          link.send(executing(plan.plan_id, m.maneuver_id), t);
          if (start_came()) return next;
        }
      }
      if (drift > 0.0 && hold_for_start_ms_ > 0 && hold()) return next;  // where the dispatcher re-plans
    } else if (const auto* u = m.data.has_value() ? m.data->get_if<imc::PopUp>() : nullptr) {
      // Its way at the surface from where the fake is (the surface run of auvplan's plans), then the hold there.
      const double north = (last_lat - u->lat) * kEarthRadiusM;
      const double east = (last_lon - u->lon) * kEarthRadiusM * std::cos(u->lat);
      const int steps = static_cast<int>(std::hypot(north, east) / 10.0);
      for (int s = 1; s <= steps; ++s) {
        const double f = 1.0 - static_cast<double>(s) / steps;
        link.send(state_at(u->lat, u->lon, f * north, f * east, 0.0), t += std::hypot(north, east) / steps / kSpeedMps);
        link.send(executing(plan.plan_id, m.maneuver_id), t);
      }
      for (int s = 0; s < 5; ++s) {
        link.send(state_at(u->lat, u->lon, 0.0, 0.0, 0.0), t += 1.0);
        link.send(executing(plan.plan_id, m.maneuver_id), t);
        if (start_came()) return next;
      }
    }
  }
  return next;
}

void FakeVehicle::serve() {
  pollfd p{listener_, POLLIN, 0};
  int waited_ms = 0;
  while (poll(&p, 1, 50) == 0) {
    if (closing_ || (waited_ms += 50) > 20000) return;  // nobody came
  }
  FakeLink link(accept(listener_, nullptr, nullptr));
  const double home_lat = kHomeLatDeg * kDegree, home_lon = kHomeLonDeg * kDegree;
  double t = 1000.0;  // the vehicle's clock: one second per sample
  std::optional<imc::PlanControl> request;
  // Idle: EstimatedState at home until a START comes.
  for (int i = 0; i < 2000 && link.open() && !request; ++i) {
    link.send(state_at(home_lat, home_lon, 0.0, 0.0, 0.0), t += 0.05);
    for (const imc::Packet& packet : link.receive(5)) {
      const auto* pc = packet.message.get_if<imc::PlanControl>();
      if (pc && pc->type == imc::PlanControlType::Request && pc->op == imc::PlanControlOp::Start &&
          packet.header.dst == kAddress) {
        request = *pc;
      }
    }
  }
  if (!request) return;
  {
    std::lock_guard lock(mutex_);
    start_ = request;
  }
  imc::PlanControl answer = *request;
  answer.arg = imc::InlineMessage();
  answer.type = behaviour_ == Behaviour::Refuse ? imc::PlanControlType::Failure : imc::PlanControlType::Success;
  answer.info = behaviour_ == Behaviour::Refuse ? refusal_ : "plan loaded";
  link.send(answer, t += 1.0);
  const double loaded_t = t;
  const auto* plan = request->arg.has_value() ? request->arg->get_if<imc::PlanSpecification>() : nullptr;
  if ((behaviour_ == Behaviour::Complete || behaviour_ == Behaviour::CompleteDrifting) && plan) {
    imc::PlanSpecification flying = *plan;
    int plans_flown = 0;
    for (;;) {
      std::optional<imc::PlanControl> next = fly(link, flying, plans_flown == 0, t);
      if (!next) break;
      // A START while executing: DUNE's plan engine switches to the new plan ("switching to new plan").
      const auto* spec = next->arg.has_value() ? next->arg->get_if<imc::PlanSpecification>() : nullptr;
      imc::PlanControl reply = *next;
      reply.arg = imc::InlineMessage();
      reply.type = spec ? imc::PlanControlType::Success : imc::PlanControlType::Failure;
      reply.info = spec ? "plan loaded" : "no plan specification";
      link.send(reply, t += 0.05);
      if (!spec) return;
      {
        std::lock_guard lock(mutex_);
        switched_to_.push_back(*spec);
      }
      flying = *spec;
      ++plans_flown;
    }
    if (!link.open()) return;
    imc::PlanControlState done;
    done.state = imc::PlanState::Ready;
    done.plan_id = flying.plan_id;
    done.last_outcome = imc::PlanOutcome::Success;
    t += 1.0;
    flown_s_ = t - loaded_t;  // before READY: the dispatcher may end and the test read it at once
    link.send(done, t);
  } else if (behaviour_ == Behaviour::RunUntilStopped && plan) {
    for (int i = 0; i < 2000 && link.open() && !received_stop_; ++i) {
      link.send(state_at(home_lat, home_lon, 0.0, 0.0, 5.0), t += 0.05);
      link.send(executing(plan->plan_id, plan->maneuvers.front().maneuver_id), t);
      for (const imc::Packet& packet : link.receive(5)) {
        const auto* pc = packet.message.get_if<imc::PlanControl>();
        if (pc && pc->type == imc::PlanControlType::Request && pc->op == imc::PlanControlOp::Stop &&
            pc->plan_id == plan->plan_id) {
          received_stop_ = true;
          // As DUNE's plan engine: SUCCESS to the request, then READY with the plan's outcome a failure.
          imc::PlanControl stopped = *pc;
          stopped.type = imc::PlanControlType::Success;
          stopped.info = "OK";
          link.send(stopped, t += 0.05);
          imc::PlanControlState ready;
          ready.state = imc::PlanState::Ready;
          ready.plan_id = plan->plan_id;
          ready.last_outcome = imc::PlanOutcome::Failure;
          link.send(ready, t);
        }
      }
    }
  }
  // Until the dispatcher hangs up (or a few seconds).
  for (int i = 0; i < 100 && link.open(); ++i) (void)link.receive(50);
}

imc::PlanSpecification small_plan(double north_m) {
  const double lat = FakeVehicle::kHomeLatDeg * kDegree + north_m / 6371008.8, lon = FakeVehicle::kHomeLonDeg * kDegree;
  imc::FollowPath north;
  north.lat = lat;
  north.lon = lon;
  north.z = 5.0f;
  north.z_units = imc::ZUnits::Depth;
  north.speed = 1.2f;
  north.points = {{0.0f, 0.0f, 0.0f}, {200.0f, 0.0f, 0.0f}};
  imc::PopUp up;
  up.lat = lat + 200.0 / 6371008.8;
  up.lon = lon;
  up.z = 5.0f;
  up.z_units = imc::ZUnits::Depth;
  up.speed = 1.2f;
  up.duration = 10;
  up.flags = imc::PopUpFlags::WaitAtSurface;
  imc::FollowPath east = north;
  east.points = {{200.0f, 0.0f, 0.0f}, {200.0f, 100.0f, 0.0f}};
  imc::PlanSpecification plan;
  plan.plan_id = "fake_plan";
  plan.start_man_id = "1";
  plan.maneuvers = {
      {"1", imc::Message(north), {}, {}}, {"2", imc::Message(up), {}, {}}, {"3", imc::Message(east), {}, {}}};
  plan.transitions = {{"1", "2", "ManeuverIsDone", {}}, {"2", "3", "ManeuverIsDone", {}}};
  return plan;
}

PlanDir::~PlanDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path, ignored);
}

PlanDir::PlanDir(const imc::PlanSpecification& plan, double max_depth_m) {
  std::string pattern = (std::filesystem::temp_directory_path() / "auvplan-dispatch-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  const std::vector<std::uint8_t> packet = imc::encode(plan);
  std::ofstream(std::filesystem::path(pattern) / "vehicle_plan.imc", std::ios::binary)
      .write(reinterpret_cast<const char*>(packet.data()), static_cast<std::streamsize>(packet.size()));
  imc::PlanLimits limits;
  limits.max_depth_m = max_depth_m;
  std::ofstream(std::filesystem::path(pattern) / "vehicle_limits.json") << imc::limits_to_json(limits).dump() << "\n";
  path = pattern;
}

}  // namespace auvplan::cli_test
