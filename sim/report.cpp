#include "sim/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "sim/segment_geometry.hpp"

namespace auvplan::sim {

namespace {

std::string fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

// Maps local metres to SVG pixels (y up -> y down) over a bounding box with a margin.
struct Frame {
  double x0, y0, x1, y1, scale;
  std::string point(double x, double y) const {
    return fixed((x - x0) * scale + 20.0, 1) + "," + fixed((y1 - y) * scale + 40.0, 1);
  }
  double width() const { return (x1 - x0) * scale + 40.0; }
  double height() const { return (y1 - y0) * scale + 60.0; }
};

std::string ring_path(const Frame& f, const Ring& ring) {
  std::string d;
  for (std::size_t i = 0; i < ring.size(); ++i) d += (i == 0 ? "M" : "L") + f.point(ring[i].x_m, ring[i].y_m);
  return d + "Z";
}

std::string regions_svg(const Frame& f, const std::vector<Region>& regions, const std::string& fill) {
  std::string out;
  for (const auto& r : regions) {
    std::string d = ring_path(f, r.outer);
    for (const auto& h : r.holes) d += ring_path(f, h);
    out += "<path d=\"" + d + "\" fill=\"" + fill + "\" fill-rule=\"evenodd\" stroke=\"none\"/>\n";
  }
  return out;
}

}  // namespace

std::string format_table(const std::vector<MonteCarloSummary>& summaries) {
  std::ostringstream out;
  out << "path          runs  coverage mean [%]  min [%]  p5 [%]  est. [%]  operation time [s]  >= 99.5 %  < 96 %\n";
  for (const auto& s : summaries) {
    char line[320];
    if (s.runs.empty()) {
      std::snprintf(line, sizeof line, "%-12s %5zu  (no run completed: no figures)\n", s.name.c_str(), s.runs.size());
      out << line;
      continue;
    }
    std::snprintf(line, sizeof line, "%-12s %5zu  %17.2f  %7.2f  %6.2f  %8.2f  %18.2f  %9d  %6d\n", s.name.c_str(),
                  s.runs.size(), 100.0 * s.coverage_mean, 100.0 * s.coverage_min, 100.0 * s.coverage_p5,
                  100.0 * s.estimated_coverage_mean, s.operation_time_mean_s, s.runs_full, s.runs_below_96);
    out << line;
    if (!s.runs.empty()) {
      std::snprintf(
          line, sizeof line,
          "             mean %.3f %% +- %.3f (standard error); full runs: 95 %% interval %.1f-%.1f %% of runs; "
          "not full: <= %.2f %% of runs (95 %% one-sided)\n",
          100.0 * s.coverage_mean, 100.0 * s.coverage_mean_stderr, 100.0 * s.full_probability_low,
          100.0 * s.full_probability_high, 100.0 * s.not_full_rate_upper);
      out << line;
    }
    if (s.runs_incomplete > 0) out << "  (" << s.runs_incomplete << " runs stopped by the time limit)\n";
  }
  return out.str();
}

nlohmann::json summaries_json(const std::vector<MonteCarloSummary>& summaries, bool with_runs) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& s : summaries) {
    nlohmann::json j = {{"coverage_mean", 100.0 * s.coverage_mean},
                        {"coverage_min", 100.0 * s.coverage_min},
                        {"coverage_p5", 100.0 * s.coverage_p5},
                        {"estimated_coverage_mean", 100.0 * s.estimated_coverage_mean},
                        {"runs_full", s.runs_full},
                        {"runs_below_96", s.runs_below_96},
                        {"runs_incomplete", s.runs_incomplete},
                        {"operation_time_mean_s", s.operation_time_mean_s},
                        {"coverage_mean_stderr", 100.0 * s.coverage_mean_stderr},
                        {"runs_full_ci95", {100.0 * s.full_probability_low, 100.0 * s.full_probability_high}},
                        {"runs_not_full_upper95", 100.0 * s.not_full_rate_upper}};
    if (s.runs.empty()) {
      // No run completed (a limit came first): no statistic exists, and a 0 would read as a measured 0 %.
      for (const char* key :
           {"coverage_mean", "coverage_min", "coverage_p5", "estimated_coverage_mean", "operation_time_mean_s",
            "coverage_mean_stderr", "runs_full_ci95", "runs_not_full_upper95"}) {
        j[key] = nullptr;
      }
    }
    if (with_runs) {
      nlohmann::json runs = nlohmann::json::array();
      for (const auto& r : s.runs) {
        runs.push_back({{"seed", r.seed},
                        {"coverage", 100.0 * r.coverage},
                        {"estimated_coverage", 100.0 * r.estimated_coverage},
                        {"operation_time_s", r.operation_time_s},
                        {"completed", r.completed}});
      }
      j["runs"] = runs;
    }
    out[s.name] = j;
  }
  return out;
}

std::string trajectory_svg(const Ring& area, const generator::Path& planned, const Trajectory& run,
                           const CoverageMap& map, const std::string& title) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  const auto grow = [&](double x, double y) {
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  };
  for (const auto& p : area) grow(p.x_m, p.y_m);
  for (const auto& s : run.samples) grow(s.true_x_m, s.true_y_m), grow(s.est_x_m, s.est_y_m);
  const double span = std::max({x1 - x0, y1 - y0, 1.0});
  Frame f{x0, y0, x1, y1, 900.0 / span};

  std::string planned_d;
  for (const auto& seg : planned.segments) {
    const double length = segment_length(seg);
    const int steps = std::max(1, static_cast<int>(std::ceil(length / 2.0)));
    for (int i = 0; i <= steps; ++i) {
      const SegmentPoint p = segment_point(seg, length * i / steps);
      planned_d += (planned_d.empty() ? "M" : "L") + f.point(p.x_m, p.y_m);
    }
  }
  std::string true_d, est_d;
  for (const auto& s : run.samples) {
    true_d += (true_d.empty() ? "M" : "L") + f.point(s.true_x_m, s.true_y_m);
    est_d += (est_d.empty() ? "M" : "L") + f.point(s.est_x_m, s.est_y_m);
  }
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fixed(f.width(), 0) << "\" height=\""
      << fixed(f.height(), 0) << "\" font-family=\"sans-serif\" font-size=\"13\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"20\" y=\"22\">" << title
      << " (grey covered, red not covered; black true, blue estimated, dashed planned)</text>\n"
      << regions_svg(f, map.covered, "#bbbbbb") << regions_svg(f, map.uncovered, "#e04040")
      << "<path d=\"" << ring_path(f, area) << "\" fill=\"none\" stroke=\"#2a9d2a\" stroke-width=\"2\"/>\n"
      << "<path d=\"" << planned_d << "\" fill=\"none\" stroke=\"#555\" stroke-dasharray=\"6,4\"/>\n"
      << "<path d=\"" << est_d << "\" fill=\"none\" stroke=\"#1f5fd0\" stroke-width=\"1\"/>\n"
      << "<path d=\"" << true_d << "\" fill=\"none\" stroke=\"black\" stroke-width=\"1.2\"/>\n"
      << "</svg>\n";
  return out.str();
}

std::string histogram_svg(const std::vector<MonteCarloSummary>& summaries) {
  // Bins of 0.5 % from the lowest run (rounded down to 1 %) to 100 %.
  double low = 100.0;
  for (const auto& s : summaries) low = std::min(low, std::floor(100.0 * s.coverage_min));
  low = std::min(low, 99.0);
  const int bins = static_cast<int>(std::round((100.0 - low) / 0.5));
  std::vector<std::vector<int>> counts(summaries.size(), std::vector<int>(static_cast<std::size_t>(bins), 0));
  int highest = 1;
  for (std::size_t k = 0; k < summaries.size(); ++k) {
    for (const auto& r : summaries[k].runs) {
      const int b = std::clamp(static_cast<int>((100.0 * r.coverage - low) / 0.5), 0, bins - 1);
      highest = std::max(highest, ++counts[k][static_cast<std::size_t>(b)]);
    }
  }
  const double width = 800.0, height = 300.0, left = 50.0, top = 40.0;
  const double bin_w = width / bins;
  const char* colours[] = {"#1f5fd0", "#e07020", "#2a9d2a", "#9040c0"};
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fixed(width + left + 20, 0) << "\" height=\""
      << fixed(height + top + 50, 0) << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << left << "\" y=\"20\">coverage per run (bins of 0.5 %)";
  for (std::size_t k = 0; k < summaries.size(); ++k) {
    out << "  <tspan fill=\"" << colours[k % 4] << "\">&#9632; " << summaries[k].name << "</tspan>";
  }
  out << "</text>\n";
  const double sub = bin_w / static_cast<double>(std::max<std::size_t>(summaries.size(), 1));
  for (std::size_t k = 0; k < summaries.size(); ++k) {
    for (int b = 0; b < bins; ++b) {
      const int c = counts[k][static_cast<std::size_t>(b)];
      if (c == 0) continue;
      const double h = height * c / highest;
      out << "<rect x=\"" << fixed(left + b * bin_w + static_cast<double>(k) * sub, 1) << "\" y=\""
          << fixed(top + height - h, 1) << "\" width=\"" << fixed(sub, 1) << "\" height=\"" << fixed(h, 1)
          << "\" fill=\"" << colours[k % 4] << "\"/>\n";
    }
  }
  for (int b = 0; b <= bins; b += 2) {
    out << "<text x=\"" << fixed(left + b * bin_w, 1) << "\" y=\"" << fixed(top + height + 16, 1)
        << "\" text-anchor=\"middle\">" << fixed(low + 0.5 * b, 0) << "</text>\n";
  }
  out << "<text x=\"10\" y=\"" << fixed(top + 10, 0) << "\">" << highest << "</text>\n"
      << "<line x1=\"" << left << "\" y1=\"" << top + height << "\" x2=\"" << left + width << "\" y2=\""
      << top + height << "\" stroke=\"black\"/>\n</svg>\n";
  return out.str();
}

}  // namespace auvplan::sim
