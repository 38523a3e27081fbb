#include "planner/system/lane_error_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <vector>

#include "generator/geometry.hpp"
#include "generator/navigation_model.hpp"
#include "generator/path_error.hpp"
#include "generator/path_planner.hpp"

namespace auvplan::system {
namespace {

// A sonar-on straight of one leg in the rectangle's frame, with the time it starts.
struct Pass {
  double along_start = 0.0, along_end = 0.0, across_start = 0.0, across_end = 0.0;
  double time_start_s = 0.0, duration_s = 0.0;
  bool covers(double s) const {
    return std::min(along_start, along_end) - 1e-9 <= s && s <= std::max(along_start, along_end) + 1e-9;
  }
  double fraction(double s) const {
    return std::abs(along_end - along_start) < 1e-9 ? 0.0 : (s - along_start) / (along_end - along_start);
  }
  double time_at(double s) const { return time_start_s + fraction(s) * duration_s; }
  double across_at(double s) const { return across_start + fraction(s) * (across_end - across_start); }
};

// Of the passes imaging one place, the one with the most overlap to spare over its 3-sigma (either image closes it).
struct BestPass {
  double margin = -std::numeric_limits<double>::infinity(), overlap = 0.0, sigma = 0.0;
  void offer(double o, double e) {
    if (o - e > margin) {
      margin = o - e;
      overlap = o;
      sigma = e;
    }
  }
  bool found() const { return margin > -std::numeric_limits<double>::infinity(); }
};

std::string format(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

}  // namespace

LaneErrorCheck check_lane_errors(const generator::Mission& m, const generator::SurveyLayout& layout,
                                 const generator::Path& path, int sections) {
  LaneErrorCheck out;
  if (!layout.cells.empty()) {
    out.not_applicable = "a decomposed area: its cells' legs run in directions of their own";
    return out;
  }
  const auto along = [&](const generator::Pose2& p) { return layout.along_of({p.x_m, p.y_m}); };
  const auto across = [&](const generator::Pose2& p) { return layout.across_of({p.x_m, p.y_m}); };
  const double length = layout.rectangle_length_m();
  // The surveyed lines: each survey step's sonar-on straights (two with a mid-leg fix), ordered across the area.
  struct Line {
    std::string name;
    std::vector<Pass> passes;
    double across_mean() const {
      double sum = 0.0;
      for (const Pass& p : passes) sum += 0.5 * (p.across_start + p.across_end);
      return sum / static_cast<double>(passes.size());
    }
  };
  std::vector<Line> lines;
  std::string last_action;
  double t = 0.0;
  for (const generator::PathSegment& s : path.segments) {
    if (s.sonar_on() && s.activity == generator::Activity::Survey) {
      if (lines.empty() || s.action != last_action) {
        const generator::PlanStep step = generator::parse_plan_step(s.action);
        lines.push_back({step.arguments.size() >= 2 ? step.arguments[0] + " -> " + step.arguments[1] : s.action, {}});
      }
      lines.back().passes.push_back({along(s.start), along(s.end), across(s.start), across(s.end), t, s.duration_s});
    }
    last_action = s.action;
    t += s.duration_s;
  }
  if (lines.empty()) {
    out.not_applicable = "the path surveys no leg";
    return out;
  }
  std::stable_sort(lines.begin(), lines.end(),
                   [](const Line& a, const Line& b) { return a.across_mean() < b.across_mean(); });
  // The marks: every pass at every section.
  const int n = std::max(sections, 2);
  struct Mark {
    std::size_t pass;
    double across_m;
  };
  std::vector<Mark> marks;
  std::vector<double> times;
  std::vector<std::vector<std::vector<std::size_t>>> at(lines.size(), std::vector<std::vector<std::size_t>>(n));
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::vector<Pass>& passes = lines[i].passes;
    for (int j = 0; j < n; ++j) {
      const double s = length * j / (n - 1);
      for (std::size_t p = 0; p < passes.size(); ++p) {
        if (!passes[p].covers(s)) continue;
        at[i][static_cast<std::size_t>(j)].push_back(marks.size());
        marks.push_back({p, passes[p].across_at(s)});
        times.push_back(passes[p].time_at(s));
      }
    }
  }
  // The pairs a lane compares: each pass of a line with each of its neighbour's at the same place.
  generator::MarkPairs pairs;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    for (int j = 0; j < n; ++j) {
      for (std::size_t a : at[i - 1][static_cast<std::size_t>(j)]) {
        for (std::size_t b : at[i][static_cast<std::size_t>(j)]) pairs.emplace_back(a, b);
      }
    }
  }
  const generator::NavigationSensors& sensors = m.navigation.sensors;
  const generator::PathErrors errors = generator::propagate_path_errors(
      sensors, m.current, generator::start_covariance(sensors, m.navigation.initial_uncertainty_m), path, times,
      &pairs);
  const Eigen::Vector2d across_dir(layout.across.x_m, layout.across.y_m), along_dir(layout.along.x_m, layout.along.y_m);

  out.applicable = true;
  out.fixes = errors.fixes;
  out.least_margin_m = std::numeric_limits<double>::infinity();
  const double r = m.sonar_range_per_side_m, width = layout.area_width_m;
  const auto compare = [&](LaneErrorSection::Kind kind, const std::string& where, double along_m, double overlap,
                           double three_sigma) {
    ++out.sections_checked;
    out.sections.push_back({kind, where, along_m, overlap, three_sigma});
    const double margin = overlap - three_sigma;
    if (margin < 0.0) ++out.violations;
    if (margin < out.least_margin_m) {
      out.least_margin_m = margin;
      out.least_margin_at = where + ": overlap " + format(overlap) + " m, 3-sigma " + format(three_sigma) + " m";
    }
  };
  const auto leg_name = [&](std::size_t i) { return lines[i].name; };
  // The area, not the rectangle, is what must be imaged: a place outside it asks nothing, and an edge or an end is
  // the area's boundary where the area does not reach the rectangle's (found on a 0.25 m grid).
  constexpr double kGridM = 0.25;
  const auto in_area = [&](double along_m, double across_m) {
    const generator::Point2 p = layout.leg_point(along_m, across_m);
    const auto on_boundary = [&](const generator::Polygon2& poly) {
      return generator::distance_to_boundary_m(poly, p) < 1e-6;  // the layout's frame is rounded
    };
    for (const generator::SurveyArea& a : m.areas) {
      if (!generator::contains(a.outline, p) && !on_boundary(a.outline)) continue;
      if (std::none_of(a.holes.begin(), a.holes.end(),
                       [&](const generator::Polygon2& h) { return generator::contains(h, p) && !on_boundary(h); }))
        return true;
    }
    return false;
  };
  // The first place inside the area going from `from` to `to` on the line across (along fixed) or along (across
  // fixed), if any.
  const auto first_inside = [&](bool vary_across, double fixed, double from, double to) -> std::optional<double> {
    const double step = from <= to ? kGridM : -kGridM;
    const int count = static_cast<int>(std::floor(std::abs(to - from) / kGridM));
    for (int k = 0; k <= count; ++k) {
      const double v = from + k * step;
      if (vary_across ? in_area(fixed, v) : in_area(v, fixed)) return v;
    }
    if (vary_across ? in_area(fixed, to) : in_area(to, fixed)) return to;
    return std::nullopt;
  };
  const auto unimaged = [&](const std::string& where, double along_m) {
    compare(LaneErrorSection::Kind::Lane, where + " (not imaged)", along_m, 0.0,
            std::numeric_limits<double>::infinity());
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (int j = 0; j < n; ++j) {
      const double s = length * j / (n - 1);
      const std::string where = " at along " + format(s) + " m";
      const auto& here = at[i][static_cast<std::size_t>(j)];
      if (here.empty()) {
        if (in_area(s, lines[i].across_mean())) unimaged("leg " + leg_name(i) + where, s);
        continue;
      }
      // The lane with the leg before: the best pair of passes (either image closes the place).
      if (i > 0) {
        const auto& before = at[i - 1][static_cast<std::size_t>(j)];
        if (before.empty()) continue;  // reported as the previous leg's
        if (!in_area(s, 0.5 * (marks[before.front()].across_m + marks[here.front()].across_m))) continue;
        BestPass best;
        for (std::size_t a : before) {
          for (std::size_t b : here) {
            best.offer(2.0 * r - std::abs(marks[b].across_m - marks[a].across_m),
                       errors.relative_three_sigma(a, b, across_dir));
          }
        }
        out.largest_lane_three_sigma_m = std::max(out.largest_lane_three_sigma_m, best.sigma);
        compare(LaneErrorSection::Kind::Lane, "lane " + leg_name(i - 1) + " / " + leg_name(i) + where, s, best.overlap,
                best.sigma);
      }
      // The outer edges: the first leg's swath beyond across 0, the last's beyond the width.
      const auto edge = [&](bool near) {
        BestPass best;
        for (std::size_t a : here) {
          const double c = marks[a].across_m;
          const std::optional<double> boundary =
              near ? first_inside(true, s, 0.0, c + r) : first_inside(true, s, width, c - r);
          if (!boundary) continue;  // the area does not come within the swath here
          best.offer(near ? *boundary - (c - r) : (c + r) - *boundary, errors.absolute_three_sigma(a, across_dir));
        }
        if (!best.found()) return;
        compare(LaneErrorSection::Kind::Edge, std::string(near ? "near" : "far") + " edge, leg " + leg_name(i) + where,
                s, best.overlap, best.sigma);
      };
      if (i == 0) edge(true);
      if (i + 1 == lines.size()) edge(false);
      // The rectangle's ends: the imaging beyond the end against the along-track 3-sigma there.
      if (j == 0 || j == n - 1) {
        BestPass best;
        for (std::size_t a : here) {
          const Pass& p = lines[i].passes[marks[a].pass];
          const std::optional<double> boundary = j == 0 ? first_inside(false, marks[a].across_m, 0.0, length)
                                                        : first_inside(false, marks[a].across_m, length, 0.0);
          if (!boundary) continue;  // the line crosses no area
          best.offer(j == 0 ? *boundary - std::min(p.along_start, p.along_end)
                            : std::max(p.along_start, p.along_end) - *boundary,
                     errors.absolute_three_sigma(a, along_dir));
        }
        if (best.found())
          compare(LaneErrorSection::Kind::End, "end of leg " + leg_name(i) + where, s, best.overlap, best.sigma);
      }
    }
  }
  out.holds = out.violations == 0;
  return out;
}

}  // namespace auvplan::system
