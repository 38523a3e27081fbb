#include "sim/leg_diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sim/segment_geometry.hpp"

namespace auvplan::sim {

using generator::PathSegment;

namespace {

// A planned straight leg as a frame: origin a, unit direction d, length.
struct LegFrame {
  double ax, ay, dx, dy, length;
  double along(double x, double y) const { return (x - ax) * dx + (y - ay) * dy; }
  double across(double x, double y) const { return dx * (y - ay) - dy * (x - ax); }  // left positive
};

LegFrame frame_of(const PathSegment& s) {
  const double length = segment_length(s);
  const double dx = length > 0.0 ? (s.end.x_m - s.start.x_m) / length : std::cos(s.start.heading_rad);
  const double dy = length > 0.0 ? (s.end.y_m - s.start.y_m) / length : std::sin(s.start.heading_rad);
  return {s.start.x_m, s.start.y_m, dx, dy, length};
}

bool inside_ring(const Ring& ring, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point2& a = ring[i];
    const Point2& b = ring[j];
    if ((a.y_m > y) != (b.y_m > y) && x < (b.x_m - a.x_m) * (y - a.y_m) / (b.y_m - a.y_m) + a.x_m) in = !in;
  }
  return in;
}

bool inside_region(const Region& r, double x, double y) {
  if (!inside_ring(r.outer, x, y)) return false;
  for (const auto& h : r.holes) {
    if (inside_ring(h, x, y)) return false;
  }
  return true;
}

enum class LossKind { Between, Edge, End };

LossKind classify(const std::vector<LegFrame>& legs, double x, double y, double end_zone) {
  bool left = false, right = false, mid = false;
  for (const auto& leg : legs) {
    const double t = leg.along(x, y);
    if (t < end_zone || t > leg.length - end_zone) continue;
    mid = true;
    // Sides relative to the first leg's direction (a leg flown the other way has its left on the other side).
    const double sign = leg.dx * legs.front().dx + leg.dy * legs.front().dy >= 0.0 ? 1.0 : -1.0;
    (sign * leg.across(x, y) > 0.0 ? left : right) = true;
  }
  if (!mid) return LossKind::End;
  return left && right ? LossKind::Between : LossKind::Edge;
}

}  // namespace

std::vector<double> planned_uncertainty(const generator::Path& path, const PlannedUncertaintyModel& model) {
  std::vector<double> u{model.initial_m};
  double current = model.initial_m;
  for (const auto& s : path.segments) {
    if (s.kind == PathSegment::Kind::SurfaceHold) {
      if (s.activity == generator::Activity::GpsFix) current = model.fix_m;
    } else if (s.kind == PathSegment::Kind::Straight) {
      current += model.growth_straight_per_m * segment_length(s);
    } else {
      current += model.growth_turning_per_m * segment_length(s);
    }
    u.push_back(current);
  }
  return u;
}

RunDiagnostics diagnose_run(const generator::Path& path, const Trajectory& run, const CoverageMap& map,
                            const PlannedUncertaintyModel& model, const DiagnosticParams& params) {
  RunDiagnostics out;
  const std::vector<double> u = planned_uncertainty(path, model);
  std::vector<LegFrame> frames;
  for (std::size_t k = 0; k < path.segments.size(); ++k) {
    const PathSegment& seg = path.segments[k];
    if (!seg.sonar_on()) continue;
    const LegFrame f = frame_of(seg);
    frames.push_back(f);
    LegDiagnostic leg;
    leg.segment = k;
    leg.length_m = f.length;
    leg.planned_3sigma_start_m = u[k];
    leg.planned_3sigma_end_m = u[k + 1];
    const TrajectorySample* last = nullptr;
    bool outside_plan = false;
    for (std::size_t i = 0; i < run.samples.size(); ++i) {
      const TrajectorySample& s = run.samples[i];
      if (s.segment != k || !s.sonar_on) continue;
      const double offset = f.across(s.true_x_m, s.true_y_m);
      const double t = f.along(s.true_x_m, s.true_y_m);
      if (!leg.imaged) {
        leg.imaged = true;
        leg.true_offset_start_m = offset;
        leg.imaged_from_m = t;
      }
      // The strip ends at the sample where the tracker switched the sonar off (swaths.cpp).
      const TrajectorySample& next = i + 1 < run.samples.size() ? run.samples[i + 1] : s;
      leg.imaged_to_m = f.along(next.true_x_m, next.true_y_m);
      leg.true_offset_end_m = offset;
      leg.true_offset_max_m = std::max(leg.true_offset_max_m, std::abs(offset));
      leg.tracking_offset_max_m = std::max(leg.tracking_offset_max_m, std::abs(f.across(s.est_x_m, s.est_y_m)));
      // The plan's model grows linearly along the leg.
      const double fraction = f.length > 0.0 ? std::clamp(t / f.length, 0.0, 1.0) : 1.0;
      const double planned = leg.planned_3sigma_start_m + fraction * (leg.planned_3sigma_end_m - leg.planned_3sigma_start_m);
      outside_plan = outside_plan || std::abs(offset) > planned;
      last = &s;
    }
    if (last) {
      // Across-track variance n^T P n with n the leg's left normal.
      const double nx = -f.dy, ny = f.dx;
      const double var = nx * nx * last->cov_xx_m2 + 2.0 * nx * ny * last->cov_xy_m2 + ny * ny * last->cov_yy_m2;
      leg.filter_3sigma_end_m = 3.0 * std::sqrt(std::max(var, 0.0));
      leg.navigation_error_end_m = nx * (last->true_x_m - last->est_x_m) + ny * (last->true_y_m - last->est_y_m);
      out.legs_outside_filter += std::abs(leg.navigation_error_end_m) > leg.filter_3sigma_end_m ? 1 : 0;
    }
    out.legs_outside_plan += outside_plan ? 1 : 0;
    out.legs.push_back(leg);
  }

  const double cell = params.cell_m;
  for (const auto& region : map.uncovered) {
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const auto& p : region.outer) {
      x0 = std::min(x0, p.x_m);
      y0 = std::min(y0, p.y_m);
      x1 = std::max(x1, p.x_m);
      y1 = std::max(y1, p.y_m);
    }
    // Cell centres on the global grid (k + 1/2) * cell inside the region's bounding box.
    for (double y = (std::floor(y0 / cell) + 0.5) * cell; y < y1; y += cell) {
      for (double x = (std::floor(x0 / cell) + 0.5) * cell; x < x1; x += cell) {
        if (!inside_region(region, x, y)) continue;
        const double a = cell * cell;
        switch (classify(frames, x, y, params.end_zone_m)) {
          case LossKind::Between: out.loss.between_legs_m2 += a; break;
          case LossKind::Edge: out.loss.outer_edges_m2 += a; break;
          case LossKind::End: out.loss.leg_ends_m2 += a; break;
        }
      }
    }
  }
  return out;
}

void NavigationErrorProfile::add(const generator::Path& path, const Trajectory& run) {
  double distance = 0.0;
  const TrajectorySample* previous = nullptr;
  for (const auto& s : run.samples) {
    if (previous) distance += std::hypot(s.true_x_m - previous->true_x_m, s.true_y_m - previous->true_y_m);
    previous = &s;
    if (s.segment < path.segments.size()) {
      const PathSegment& seg = path.segments[s.segment];
      if (seg.kind == PathSegment::Kind::SurfaceHold && seg.activity == generator::Activity::GpsFix) distance = 0.0;
      if (!s.sonar_on || !seg.sonar_on()) continue;
    } else {
      continue;
    }
    const LegFrame f = frame_of(path.segments[s.segment]);
    const double nx = -f.dy, ny = f.dx;
    const double error = nx * (s.true_x_m - s.est_x_m) + ny * (s.true_y_m - s.est_y_m);
    const double var = nx * nx * s.cov_xx_m2 + 2.0 * nx * ny * s.cov_xy_m2 + ny * ny * s.cov_yy_m2;
    const auto bin = static_cast<std::size_t>(distance / bin_m_);
    if (bin >= count_.size()) {
      count_.resize(bin + 1, 0);
      sum_error2_.resize(bin + 1, 0.0);
      sum_variance_.resize(bin + 1, 0.0);
    }
    ++count_[bin];
    sum_error2_[bin] += error * error;
    sum_variance_[bin] += var;
  }
}

std::vector<NavigationErrorProfile::Bin> NavigationErrorProfile::bins() const {
  std::vector<Bin> out;
  for (std::size_t i = 0; i < count_.size(); ++i) {
    if (count_[i] == 0) continue;
    const double n = static_cast<double>(count_[i]);
    out.push_back({(static_cast<double>(i) + 0.5) * bin_m_, count_[i], 3.0 * std::sqrt(sum_error2_[i] / n),
                   3.0 * std::sqrt(sum_variance_[i] / n)});
  }
  return out;
}

std::string NavigationErrorProfile::format() const {
  std::string out = "  distance since start/fix [m]  samples  true 3-sigma [m]  filter 3-sigma [m]  true/distance\n";
  char line[160];
  for (const auto& b : bins()) {
    std::snprintf(line, sizeof line, "  %28.0f  %7ld  %16.2f  %18.2f  %13.4f\n", b.distance_m, b.samples, b.true_3sigma_m,
                  b.filter_3sigma_m, b.true_3sigma_m / b.distance_m);
    out += line;
  }
  return out;
}

namespace {

// A survey line as flown: the frame of its first imaged leg and the true offsets where it starts and ends.
struct FlownLine {
  LegFrame frame;
  double offset_start_m, offset_end_m;
};

std::vector<FlownLine> flown_lines(const generator::Path& path, const RunDiagnostics& run) {
  std::vector<FlownLine> lines;
  for (const LegDiagnostic& leg : run.legs) {
    if (!leg.imaged || leg.segment >= path.segments.size()) continue;
    const LegFrame f = frame_of(path.segments[leg.segment]);
    if (!lines.empty()) {
      const LegFrame& last = lines.back().frame;
      const bool same_line = f.dx * last.dx + f.dy * last.dy > 0.999 && std::abs(last.across(f.ax, f.ay)) < 1.0;
      if (same_line) {
        lines.back().offset_end_m = leg.true_offset_end_m;
        continue;
      }
    }
    lines.push_back({f, leg.true_offset_start_m, leg.true_offset_end_m});
  }
  return lines;
}

}  // namespace

void LaneOpeningProfile::add(const generator::Path& path, const RunDiagnostics& run) {
  const std::vector<FlownLine> lines = flown_lines(path, run);
  for (std::size_t k = 0; k + 1 < lines.size(); ++k) {
    const LegFrame& a = lines[k].frame;
    const LegFrame& b = lines[k + 1].frame;
    if (a.dx * b.dx + a.dy * b.dy > -0.999) continue;  // not anti-parallel: not a lane of a lawnmower pattern
    const double side = a.across(b.ax, b.ay);         // where line k+1 lies, left of line k positive
    bool between = false;
    for (std::size_t j = 0; j < lines.size(); ++j) {
      const double c = a.across(lines[j].frame.ax, lines[j].frame.ay);
      between = between || (j != k && j != k + 1 && c * side > 0.0 && std::abs(c) < std::abs(side) - 0.5);
    }
    if (between) continue;
    // Line k+1 is flown the other way, so its left offset is a displacement along -n_k: the distance between the
    // tracks changes by -(offset_k + offset_k+1), measured towards line k+1.
    const double towards = side >= 0.0 ? 1.0 : -1.0;
    const double joined = -towards * (lines[k].offset_end_m + lines[k + 1].offset_start_m);
    const double far = -towards * (lines[k].offset_start_m + lines[k + 1].offset_end_m);
    ++lanes_;
    sum_joined2_ += joined * joined;
    sum_far2_ += far * far;
  }
}

double LaneOpeningProfile::joined_3sigma_m() const {
  return lanes_ > 0 ? 3.0 * std::sqrt(sum_joined2_ / static_cast<double>(lanes_)) : 0.0;
}

double LaneOpeningProfile::far_3sigma_m() const {
  return lanes_ > 0 ? 3.0 * std::sqrt(sum_far2_ / static_cast<double>(lanes_)) : 0.0;
}

std::string LaneOpeningProfile::format() const {
  char line[200];
  std::snprintf(line, sizeof line,
                "  lanes between neighbouring lines flown one after the other: %ld; 3-sigma of their opening: joined "
                "end %.2f m, far end %.2f m\n",
                lanes_, joined_3sigma_m(), far_3sigma_m());
  return line;
}

std::string format_diagnostics(const RunDiagnostics& d) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "uncovered %.0f m2: between legs %.0f, outer edges %.0f, leg ends %.0f\n",
                d.loss.total_m2(), d.loss.between_legs_m2, d.loss.outer_edges_m2, d.loss.leg_ends_m2);
  out += line;
  out += "  seg  length  plan3s(start,end)  filter3s  nav.err  true offset(start,end,max)  tracking  imaged along [from,to]\n";
  for (const auto& l : d.legs) {
    std::snprintf(line, sizeof line, "  %3zu  %6.1f  %7.2f %7.2f  %8.2f  %7.2f  %8.2f %8.2f %7.2f  %8.2f  [%.1f, %.1f]\n",
                  l.segment, l.length_m, l.planned_3sigma_start_m, l.planned_3sigma_end_m, l.filter_3sigma_end_m,
                  l.navigation_error_end_m,
                  l.true_offset_start_m, l.true_offset_end_m, l.true_offset_max_m, l.tracking_offset_max_m,
                  l.imaged_from_m, l.imaged_to_m);
    out += line;
  }
  std::snprintf(line, sizeof line, "  legs outside the plan's 3-sigma: %d, navigation error outside the filter's 3-sigma at the end: %d\n",
                d.legs_outside_plan, d.legs_outside_filter);
  return out + line;
}

}  // namespace auvplan::sim
