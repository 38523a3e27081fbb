#include "planner/cli/campaign_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

namespace auvplan::cli {

namespace {

constexpr double kPanelHeight = 170.0;  // plot area
constexpr double kStep = 34.0;          // per variation
constexpr double kLeft = 56.0, kTop = 46.0, kGap = 60.0, kBottom = 96.0;

std::string num(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", x);
  return text;
}

std::string escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

// The x label of a row: the values of the fields that take more than one value over the campaign.
struct Labeller {
  bool grade, current, noise, seed, runs;
  explicit Labeller(const std::vector<CellRow>& rows) {
    std::set<std::string> g, c, n, s, r;
    for (const auto& x : rows) {
      g.insert(x.navigation_grade);
      c.insert(x.current);
      n.insert(num(x.noise_scale));
      s.insert(std::to_string(x.seed));
      r.insert(std::to_string(x.runs));
    }
    grade = g.size() > 1, current = c.size() > 1, noise = n.size() > 1, seed = s.size() > 1, runs = r.size() > 1;
  }
  std::string operator()(const CellRow& x) const {
    std::ostringstream out;
    const auto part = [&](bool on, const std::string& text) {
      if (!on) return;
      if (out.tellp() > 0) out << " ";
      out << text;
    };
    part(grade, x.navigation_grade);
    part(current, "current " + x.current);
    std::ostringstream noise_text;
    noise_text << "noise x" << x.noise_scale;
    part(noise, noise_text.str());
    part(seed, "seed " + std::to_string(x.seed));
    part(runs, std::to_string(x.runs) + " runs");
    return out.str().empty() ? std::string("all") : out.str();
  }
};

struct Point {
  double value, low, high;
  bool planned;
};

// One panel at (x0, y0): axis from `low` to `high` percent, one point with its interval per row.
void panel(std::ostringstream& svg, double x0, double y0, const std::string& title, const std::vector<Point>& points,
           const std::vector<std::string>& labels, double low, double high, const std::string& colour) {
  const double width = kStep * static_cast<double>(points.size()) + 20.0;
  const auto y = [&](double v) { return y0 + kPanelHeight * (1.0 - (std::clamp(v, low, high) - low) / (high - low)); };
  svg << "<text x='" << num(x0) << "' y='" << num(y0 - 8) << "' font-size='12'>" << escape(title) << "</text>\n";
  svg << "<rect x='" << num(x0) << "' y='" << num(y0) << "' width='" << num(width) << "' height='" << num(kPanelHeight)
      << "' fill='none' stroke='#888'/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double v = low + (high - low) * k / 4.0;
    svg << "<line x1='" << num(x0) << "' x2='" << num(x0 + width) << "' y1='" << num(y(v)) << "' y2='" << num(y(v))
        << "' stroke='#eee'/><text x='" << num(x0 - 4) << "' y='" << num(y(v) + 4)
        << "' font-size='10' text-anchor='end'>" << num(v) << "</text>\n";
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = x0 + 20.0 + kStep * static_cast<double>(i);
    svg << "<text transform='translate(" << num(x + 3) << "," << num(y0 + kPanelHeight + 10)
        << ") rotate(40)' font-size='9'>" << escape(labels[i]) << "</text>\n";
    const Point& p = points[i];
    if (!p.planned) {
      svg << "<text x='" << num(x) << "' y='" << num(y0 + kPanelHeight / 2) << "' font-size='9' text-anchor='middle' "
          << "fill='#a00'>no plan</text>\n";
      continue;
    }
    svg << "<line x1='" << num(x) << "' x2='" << num(x) << "' y1='" << num(y(p.low)) << "' y2='" << num(y(p.high))
        << "' stroke='" << colour << "' stroke-width='1.5'/>"
        << "<line x1='" << num(x - 4) << "' x2='" << num(x + 4) << "' y1='" << num(y(p.low)) << "' y2='"
        << num(y(p.low)) << "' stroke='" << colour << "'/>"
        << "<line x1='" << num(x - 4) << "' x2='" << num(x + 4) << "' y1='" << num(y(p.high)) << "' y2='"
        << num(y(p.high)) << "' stroke='" << colour << "'/>"
        << "<circle cx='" << num(x) << "' cy='" << num(y(p.value)) << "' r='3' fill='" << colour << "'/>\n";
  }
}

}  // namespace

std::string campaign_svg(const std::vector<CellRow>& rows) {
  const Labeller label(rows);
  std::vector<std::string> missions;
  for (const auto& r : rows)
    if (std::find(missions.begin(), missions.end(), r.mission) == missions.end()) missions.push_back(r.mission);
  std::size_t widest = 1;
  double coverage_low = 100.0;
  for (const auto& m : missions)
    widest =
        std::max<std::size_t>(widest, static_cast<std::size_t>(std::count_if(
                                          rows.begin(), rows.end(), [&](const CellRow& r) { return r.mission == m; })));
  for (const auto& r : rows)
    if (r.planned) coverage_low = std::min(coverage_low, r.coverage_mean - 1.96 * r.coverage_mean_stderr);
  // The coverage axis from a whole percent below the lowest interval (at least 1 % wide) to 100 %.
  coverage_low = std::clamp(std::floor(coverage_low), 0.0, 99.0);
  const double panel_width = kStep * static_cast<double>(widest) + 20.0;
  const double width = std::max(760.0, kLeft + 2.0 * panel_width + kGap + 20.0);  // at least the title's width
  const double row_height = kTop + kPanelHeight + kBottom;
  const double height = 30.0 + row_height * static_cast<double>(missions.size());
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << num(width) << "' height='" << num(height)
      << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='10' y='20' font-size='14'>Campaign: mean coverage (95 % interval) and full runs (>= 99.5 %, "
         "Clopper-Pearson 95 %), per cell</text>\n";
  for (std::size_t m = 0; m < missions.size(); ++m) {
    std::vector<Point> coverage, full;
    std::vector<std::string> labels;
    for (const auto& r : rows) {
      if (r.mission != missions[m]) continue;
      labels.push_back(label(r));
      const double half = 1.96 * r.coverage_mean_stderr;
      coverage.push_back({r.coverage_mean, r.coverage_mean - half, std::min(100.0, r.coverage_mean + half), r.planned});
      const double rate = r.runs > 0 ? 100.0 * r.runs_full / r.runs : 0.0;
      full.push_back({rate, r.runs_full_low, r.runs_full_high, r.planned});
    }
    const double y0 = 30.0 + row_height * static_cast<double>(m) + kTop;
    panel(svg, kLeft, y0, missions[m] + ": mean coverage (%)", coverage, labels, coverage_low, 100.0, "#1f77b4");
    panel(svg, kLeft + panel_width + kGap, y0, missions[m] + ": full runs (%)", full, labels, 0.0, 100.0, "#d62728");
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace auvplan::cli
