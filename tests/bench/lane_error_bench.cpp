// Which lane layouts and fix placements close every lane under the vehicle's own error-state model (issue 15,
// target 1)? For each leg direction, leg count and split of the lane model's layouts, every plan of the lane
// problem's shape (each turn a plain transit or a GPS fix, each leg plain or with a mid-leg fix: 2^(2n - 1) plans)
// is flown by the Path Planner and checked by planner/system/lane_error_check; the table gives, per layout, the
// plans whose lanes, edges and ends all hold at 3-sigma, the quickest of them, and the quickest of all with its
// least margin. It does not ask the lane problem's linear growth numbers: it asks whether any plan of that shape
// could be certified under a model that knows the heading-bias walk and its correlation through a turn.
//
//   lane_error_bench MISSION [MAX_EXTRA_LEGS=2] [TIME_BOUND_S] [MAX_CHOICES=13]
// (layouts with more than MAX_CHOICES binary choices, 2n - 1 for n legs, are skipped: 2^13 plans take minutes)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "generator/lane_problem.hpp"
#include "generator/mission.hpp"
#include "generator/path_planner.hpp"
#include "planner/system/lane_error_check.hpp"

using namespace auvplan;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: lane_error_bench MISSION [MAX_EXTRA_LEGS=2] [TIME_BOUND_S] [MAX_CHOICES=13]\n");
    return 2;
  }
  try {
    const generator::Mission mission = generator::load_mission(argv[1]);
    const int max_extra = argc > 2 ? std::atoi(argv[2]) : 2;
    const double bound = argc > 3 ? std::atof(argv[3]) : std::numeric_limits<double>::infinity();
    const std::size_t max_choices = argc > 4 ? static_cast<std::size_t>(std::atoi(argv[4])) : 13;
    using Along = generator::GeneratorParameters::LegsAlong;
    using Split = generator::LaneLayoutOptions::Split;
    std::printf(
        "| legs along | legs | split | plans | hold at 3-sigma | quickest holding [s] | holding within %.0f s "
        "| quickest of all [s] (least margin [m]) |\n|---|---|---|---|---|---|---|---|\n",
        bound);
    for (const Along along : {Along::LongestEdge, Along::ShortestEdge}) {
      generator::Mission m = mission;
      m.parameters.legs_along = along;
      for (int extra = 0; extra <= max_extra; ++extra) {
        for (const Split split : {Split::Parallel, Split::Joined}) {
          const generator::GeneratedProblem g = generator::generate_lane_problem(m, {split, extra, true});
          const auto& legs = g.layout.legs;
          const std::size_t n = legs.size();
          if (2 * n - 1 > std::min<std::size_t>(max_choices, 20)) continue;
          std::size_t holding = 0, within = 0, plans = 0;
          double quickest_holding = std::numeric_limits<double>::infinity();
          double quickest = std::numeric_limits<double>::infinity(), quickest_margin = 0.0;
          for (unsigned mask = 0; mask < (1u << (2 * n - 1)); ++mask) {
            std::vector<generator::PlanStep> steps;
            for (std::size_t i = 0; i < n; ++i) {
              const bool gps_turn = i > 0 && (mask >> (n + i - 1)) & 1u;
              if (gps_turn && !m.gps.allowed) goto next;
              {
                const auto& move = gps_turn ? g.layout.gps_transits[i] : g.layout.transits[i];
                steps.push_back({gps_turn ? "transit_gps" : "transit", {move.from, move.to}});
              }
              if (((mask >> i) & 1u) && !m.gps.allowed) goto next;
              steps.push_back({(mask >> i) & 1u ? "survey_fix_mid" : "survey", {legs[i].a, legs[i].b}});
            }
            {
              ++plans;
              const generator::PlannedPath p = generator::plan_path(steps, g, m);
              const double t = p.path.duration_s();
              const system::LaneErrorCheck c = system::check_lane_errors(m, p.layout, p.path);
              if (c.holds) {
                ++holding;
                quickest_holding = std::min(quickest_holding, t);
                if (t <= bound) ++within;
              }
              if (t < quickest) {
                quickest = t;
                quickest_margin = c.least_margin_m;
              }
            }
          next:;
          }
          std::printf("| %s | %zu | %s | %zu | %zu | %.1f | %zu | %.1f (%.2f) |\n",
                      along == Along::LongestEdge ? "longest" : "shortest", n,
                      split == Split::Parallel ? "parallel" : "joined", plans, holding, quickest_holding, within,
                      quickest, quickest_margin);
          std::fflush(stdout);
        }
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lane_error_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
