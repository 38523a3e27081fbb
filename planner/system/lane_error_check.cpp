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

std::vector<Line> surveyed_lines(const generator::SurveyLayout& layout, const generator::Path& path) {
  const auto along = [&](const generator::Pose2& p) { return layout.along_of({p.x_m, p.y_m}); };
  const auto across = [&](const generator::Pose2& p) { return layout.across_of({p.x_m, p.y_m}); };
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
  std::stable_sort(lines.begin(), lines.end(),
                   [](const Line& a, const Line& b) { return a.across_mean() < b.across_mean(); });
  return lines;
}

// The instants the error model is asked about: every pass of every line at every place along the rectangle.
struct Marks {
  struct Mark {
    std::size_t pass;
    double across_m;
  };
  std::vector<Mark> marks;
  std::vector<double> times_s;
  std::vector<std::vector<std::vector<std::size_t>>> at;  // [line][place]: the marks there

  Marks(const std::vector<Line>& lines, double length_m, int places)
      : at(lines.size(), std::vector<std::vector<std::size_t>>(static_cast<std::size_t>(places))) {
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const std::vector<Pass>& passes = lines[i].passes;
      for (int j = 0; j < places; ++j) {
        const double s = length_m * j / (places - 1);
        for (std::size_t p = 0; p < passes.size(); ++p) {
          if (!passes[p].covers(s)) continue;
          at[i][static_cast<std::size_t>(j)].push_back(marks.size());
          marks.push_back({p, passes[p].across_at(s)});
          times_s.push_back(passes[p].time_at(s));
        }
      }
    }
  }
  const std::vector<std::size_t>& here(std::size_t line, int place) const {
    return at[line][static_cast<std::size_t>(place)];
  }
  // The pairs a lane compares: each pass of a line with each of its neighbour's at the same place.
  generator::MarkPairs neighbour_pairs() const {
    generator::MarkPairs pairs;
    for (std::size_t i = 1; i < at.size(); ++i) {
      for (std::size_t j = 0; j < at[i].size(); ++j) {
        for (std::size_t a : at[i - 1][j]) {
          for (std::size_t b : at[i][j]) pairs.emplace_back(a, b);
        }
      }
    }
    return pairs;
  }
};

// The area, not the rectangle, is what must be imaged: a place outside it asks nothing, and an edge or an end is
// the area's boundary where the area does not reach the rectangle's (found on a 0.25 m grid).
class AreaProbe {
 public:
  AreaProbe(const generator::Mission& m, const generator::SurveyLayout& layout) : mission_(m), layout_(layout) {}

  bool contains(double along_m, double across_m) const {
    const generator::Point2 p = layout_.leg_point(along_m, across_m);
    const auto on_boundary = [&](const generator::Polygon2& poly) {
      return generator::distance_to_boundary_m(poly, p) < 1e-6;  // the layout's frame is rounded
    };
    for (const generator::SurveyArea& a : mission_.areas) {
      if (!generator::contains(a.outline, p) && !on_boundary(a.outline)) continue;
      if (std::none_of(a.holes.begin(), a.holes.end(),
                       [&](const generator::Polygon2& h) { return generator::contains(h, p) && !on_boundary(h); }))
        return true;
    }
    return false;
  }

  // The first place inside the area going from `from` to `to` on the line across (along fixed) or along (across
  // fixed), if any.
  std::optional<double> first_inside(bool vary_across, double fixed, double from, double to) const {
    const double step = from <= to ? kGridM : -kGridM;
    const int count = static_cast<int>(std::floor(std::abs(to - from) / kGridM));
    for (int k = 0; k <= count; ++k) {
      const double v = from + k * step;
      if (vary_across ? contains(fixed, v) : contains(v, fixed)) return v;
    }
    if (vary_across ? contains(fixed, to) : contains(to, fixed)) return to;
    return std::nullopt;
  }

 private:
  static constexpr double kGridM = 0.25;
  const generator::Mission& mission_;
  const generator::SurveyLayout& layout_;
};

// The comparisons at one line's place: its lane with the line before, the outer edges, the rectangle's ends.
class SectionChecks {
 public:
  SectionChecks(const std::vector<Line>& lines, const Marks& marks, const generator::PathErrors& errors,
                const AreaProbe& area, const generator::SurveyLayout& layout, double sonar_range_m, int places,
                LaneErrorCheck& out)
      : lines_(lines),
        marks_(marks),
        errors_(errors),
        area_(area),
        across_dir_(layout.across.x_m, layout.across.y_m),
        along_dir_(layout.along.x_m, layout.along.y_m),
        range_(sonar_range_m),
        width_(layout.area_width_m),
        length_(layout.rectangle_length_m()),
        places_(places),
        out_(out) {}

  void check(std::size_t i, int j) const {
    const double s = along(j);
    const std::string where = " at along " + format(s) + " m";
    if (marks_.here(i, j).empty()) {
      if (area_.contains(s, lines_[i].across_mean())) {
        compare(LaneErrorSection::Kind::Lane, "leg " + lines_[i].name + where + " (not imaged)", s, 0.0,
                std::numeric_limits<double>::infinity());
      }
      return;
    }
    if (i > 0) lane(i, j, where);
    if (i == 0) edge(i, j, true, where);
    if (i + 1 == lines_.size()) edge(i, j, false, where);
    if (j == 0 || j == places_ - 1) end(i, j, where);
  }

 private:
  double along(int j) const { return length_ * j / (places_ - 1); }
  double across(std::size_t mark) const { return marks_.marks[mark].across_m; }

  void compare(LaneErrorSection::Kind kind, const std::string& where, double along_m, double overlap,
               double three_sigma) const {
    ++out_.sections_checked;
    out_.sections.push_back({kind, where, along_m, overlap, three_sigma});
    const double margin = overlap - three_sigma;
    if (margin < 0.0) ++out_.violations;
    if (margin < out_.least_margin_m) {
      out_.least_margin_m = margin;
      out_.least_margin_at = where + ": overlap " + format(overlap) + " m, 3-sigma " + format(three_sigma) + " m";
    }
  }

  // The lane with the line before: the best pair of passes (either image closes the place).
  void lane(std::size_t i, int j, const std::string& where) const {
    const std::vector<std::size_t>& before = marks_.here(i - 1, j);
    const std::vector<std::size_t>& here = marks_.here(i, j);
    if (before.empty()) return;  // reported as the previous line's
    const double s = along(j);
    if (!area_.contains(s, 0.5 * (across(before.front()) + across(here.front())))) return;
    BestPass best;
    for (std::size_t a : before) {
      for (std::size_t b : here) {
        best.offer(2.0 * range_ - std::abs(across(b) - across(a)), errors_.relative_three_sigma(a, b, across_dir_));
      }
    }
    out_.largest_lane_three_sigma_m = std::max(out_.largest_lane_three_sigma_m, best.sigma);
    compare(LaneErrorSection::Kind::Lane, "lane " + lines_[i - 1].name + " / " + lines_[i].name + where, s,
            best.overlap, best.sigma);
  }

  // The outer edges: the first line's swath beyond across 0, the last's beyond the width.
  void edge(std::size_t i, int j, bool near, const std::string& where) const {
    const double s = along(j);
    BestPass best;
    for (std::size_t a : marks_.here(i, j)) {
      const double c = across(a);
      const std::optional<double> boundary =
          near ? area_.first_inside(true, s, 0.0, c + range_) : area_.first_inside(true, s, width_, c - range_);
      if (!boundary) continue;  // the area does not come within the swath here
      best.offer(near ? *boundary - (c - range_) : (c + range_) - *boundary,
                 errors_.absolute_three_sigma(a, across_dir_));
    }
    if (!best.found()) return;
    compare(LaneErrorSection::Kind::Edge, std::string(near ? "near" : "far") + " edge, leg " + lines_[i].name + where,
            s, best.overlap, best.sigma);
  }

  // The rectangle's ends: the imaging beyond the end against the along-track 3-sigma there.
  void end(std::size_t i, int j, const std::string& where) const {
    BestPass best;
    for (std::size_t a : marks_.here(i, j)) {
      const Pass& p = lines_[i].passes[marks_.marks[a].pass];
      const std::optional<double> boundary = j == 0 ? area_.first_inside(false, across(a), 0.0, length_)
                                                    : area_.first_inside(false, across(a), length_, 0.0);
      if (!boundary) continue;  // the line crosses no area
      best.offer(
          j == 0 ? *boundary - std::min(p.along_start, p.along_end) : std::max(p.along_start, p.along_end) - *boundary,
          errors_.absolute_three_sigma(a, along_dir_));
    }
    if (best.found())
      compare(LaneErrorSection::Kind::End, "end of leg " + lines_[i].name + where, along(j), best.overlap, best.sigma);
  }

  const std::vector<Line>& lines_;
  const Marks& marks_;
  const generator::PathErrors& errors_;
  const AreaProbe& area_;
  const Eigen::Vector2d across_dir_, along_dir_;
  const double range_, width_, length_;
  const int places_;
  LaneErrorCheck& out_;
};

}  // namespace

LaneErrorCheck check_lane_errors(const generator::Mission& m, const generator::SurveyLayout& layout,
                                 const generator::Path& path, int sections) {
  LaneErrorCheck out;
  if (!layout.cells.empty()) {
    out.not_applicable = "a decomposed area: its cells' legs run in directions of their own";
    return out;
  }
  const std::vector<Line> lines = surveyed_lines(layout, path);
  if (lines.empty()) {
    out.not_applicable = "the path surveys no leg";
    return out;
  }
  const int places = std::max(sections, 2);
  const Marks marks(lines, layout.rectangle_length_m(), places);
  const generator::MarkPairs pairs = marks.neighbour_pairs();
  const generator::NavigationSensors& sensors = m.navigation.sensors;
  const generator::PathErrors errors = generator::propagate_path_errors(
      sensors, m.current, generator::start_covariance(sensors, m.navigation.initial_uncertainty_m), path, marks.times_s,
      &pairs);

  out.applicable = true;
  out.fixes = errors.fixes;
  out.least_margin_m = std::numeric_limits<double>::infinity();
  const AreaProbe area(m, layout);
  const SectionChecks checks(lines, marks, errors, area, layout, m.sonar_range_per_side_m, places, out);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (int j = 0; j < places; ++j) checks.check(i, j);
  }
  out.holds = out.violations == 0;
  return out;
}

}  // namespace auvplan::system
