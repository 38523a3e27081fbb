#include "planner/system/planning_system.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "generator/area_decomposition.hpp"
#include "generator/rounding.hpp"
#include "model/error.hpp"
#include "model/survey_domain.hpp"
#include "model/survey_domain_variant.hpp"
#include "planner/operator_counting.hpp"
#include "planner/system/coverage_check.hpp"
#include "planner/system/sub_problem.hpp"
#include "verify/validator.hpp"

namespace auvplan::system {

using generator::Mission;

namespace {

generator::Region swath_region(const CoverageCheck& c) {
  generator::Region r;
  for (const generator::Polygon2& s : c.swaths) r.push_back({s, {}});
  return r;
}

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Visits [0, count) of a plan, legs renumbered compactly.
MissionPlan take(const MissionPlan& plan, std::size_t count) {
  MissionPlan out;
  std::vector<int> index(plan.leg_across.size(), -1);
  for (std::size_t i = 0; i < count && i < plan.visits.size(); ++i) {
    Visit v = plan.visits[i];
    auto& slot = index[static_cast<std::size_t>(v.leg)];
    if (slot < 0) {
      slot = static_cast<int>(out.leg_across.size());
      out.leg_across.push_back(plan.leg_across[static_cast<std::size_t>(v.leg)]);
      out.layout_leg.push_back(static_cast<std::size_t>(v.leg) < plan.layout_leg.size()
                                   ? plan.layout_leg[static_cast<std::size_t>(v.leg)]
                                   : -1);
    }
    v.leg = slot;
    out.visits.push_back(v);
  }
  return out;
}

std::string hint(const std::string& why) {
  return why.empty() ? "" : " (" + why + ")";
}

bool covers(const Realisation& r) {
  return r.credited_width_m >= r.area_width_m - 1e-9;
}

std::string metres(double v) {  // for the explanations
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

struct Candidate {
  MissionPlan plan;
  Realisation real;
  double cost = 0.0;
  std::size_t fix_visit = 0;  // where the forced action is
};

class System {
 public:
  System(const Mission& m, const SystemOptions& o) : m_(m), o_(o), areas_(m), start_(Clock::now()) {}

  SystemResult run() {
    SystemResult result;
    say("generating the initial problem");
    try {
      result.initial = generator::generate_problem(m_);
    } catch (const model::InputError& e) {
      // The mission itself was read and checked; the generator's refusal here means no plan can cover the area.
      result.status = SystemResult::Status::Infeasible;
      result.explanation = e.what();
      result.planning_time_s = seconds_since(start_);
      return result;
    }
    // The problem `generate` writes, unchanged: one code path for both commands (issue 21). The spare leg that once
    // kept has_survey's final hand-over possible here is gone; the repaired domain (the default) needs none, and
    // has_survey is the thesis's fix as it was, with its lost plans (docs/verification.md).
    base_ = result.initial.layout;
    // A decomposed area (issue 16) is realised cell by cell (realise_cells) and its coverage checked geometrically
    // over the real region; Algorithm 3.1's sub-problems lay legs across one rectangle, so it is planned once.
    cells_ = !base_.cells.empty();
    // The realisation and coverage check after a search, and the caller's outputs after planning, are passes over
    // the legs like the generation and cannot be interrupted: a search leaves them twice the generation's time (224
    // legs: generation 0.34 s, planning's realisation and the outputs 0.2-0.6 s, which a 3 s limit overran).
    const double uninterruptible_s = 2.0 * seconds_since(start_);
    const double initial_budget = o_.iterate ? 0.4 * o_.time_limit_s : o_.time_limit_s;

    // Initial plan, with a width margin when the full model credits less than the linearised one promised.
    double margin = 0.0;
    double short_credit_m = 0.0, base_width_m = 0.0;  // of the last attempt whose plan the full model did not cover
    double short_uncovered_m2 = 0.0;                  // over cells: what that plan left of the region
    std::optional<Candidate> best;
    std::vector<int> extra_cell_legs;  // per cell: legs added after a realisation left it uncovered
    // Over cells one attempt more: a cell re-laid with more legs (below) needs a plan of its own.
    const int attempts = cells_ ? 4 : 3;
    std::vector<verify::PlanStep> fallback;  // over cells: the Task Planner's fallback for base_ (below)
    std::size_t fallback_legs = 0;           // the legs of the layout it was found for
    for (int attempt = 0; attempt < attempts && !best; ++attempt) {
      model::Problem problem = result.initial.problem;
      if (margin > 0.0) widen(problem, margin);
      say(attempt == 0 ? "planning the initial problem" : "re-planning the initial problem with a width margin");
      SubPlan sp;
      sp.label = attempt == 0 ? "initial" : "initial, width margin " + std::to_string(margin) + " m";
      sp.problem = problem;
      sp.options = result.initial.options;
      // Within what is left of the limit: the problem generation before it counts. Over cells every leg is to be
      // surveyed, and the problem's transits join only near leg ends: finding an order is finding a Hamiltonian path,
      // where the greedy search, whose relaxation does not see a leg cut off by the legs surveyed around it, can get
      // lost (random area 012, 30 legs: its first plan after 44 s). A plan of every leg found over the layout's
      // transits (every_leg_steps; the no-fix lawnmower where its moves are all there) is the search's fallback: if
      // the search finds no first plan in its time, that one is its plan instead of none.
      // Searched once per layout (at most 4 x 5000 nodes: 0.1-0.5 s where the orderings fail; at 50000, tried, random
      // area 018 took 21 s of a 10 s limit over its four attempts).
      if (cells_ && fallback_legs != base_.legs.size()) {
        fallback = every_leg_steps(base_, 5000);
        fallback_legs = base_.legs.size();
      }
      const double left = o_.time_limit_s - seconds_since(start_) - uninterruptible_s;
      sp.result = plan_task(model::survey_domain(sp.options), problem,
                            std::max(0.05, std::min(std::max(0.2, initial_budget / (attempt + 1)), left)),
                            search_memory(), o_.check_optimality_certificates, fallback);
      result.stopped_by_memory = result.stopped_by_memory || sp.result.memory_limited;
      // Planning once, the initial search has the whole limit: its end by time is the limit's.
      result.stopped_by_time = result.stopped_by_time || (!o_.iterate && sp.result.time_limited);
      if (sp.result.status != TaskPlanResult::Status::Solved) {
        result.sub_plans.push_back(sp);
        result.status = SystemResult::Status::Infeasible;
        // After the first attempt the problem is the initial one widened: say why, or the message would claim the
        // mission's own initial problem unsolvable although it was solved (found by tests/bench/random_missions.py).
        // Over cells the width sum says nothing (a cell's legs overlap others' strips): what the last plan left
        // uncovered does.
        const std::string what =
            attempt == 0 ? "the initial problem"
            : cells_     ? "the initial problem re-laid with more legs in the cells the last plan left uncovered (" +
                           metres(short_uncovered_m2) + " m^2 of the region in the full model)"
                     : "the initial problem with a width margin of " + metres(margin) + " m (its plan covers only " +
                           metres(short_credit_m) + " of " + metres(base_width_m) +
                           " m in the full model: run-in and run-out of 2u per leg and the growth on the real "
                           "moves; the linearised problem is optimistic)";
        result.explanation =
            sp.result.status == TaskPlanResult::Status::Unsolvable
                ? "the Task Planner proved " + what + " unsolvable: " + sp.result.reason +
                      hint(model::known_loss(model::variant_of(sp.options), result.initial.data.require_data_handover))
            : sp.result.status == TaskPlanResult::Status::Invalid
                ? "no valid plan for " + what + ": " + sp.result.reason
                : "the Task Planner found no plan for " + what + " within the time limit: " + sp.result.reason;
        result.planning_time_s = seconds_since(start_);
        return result;
      }
      Candidate c;
      c.plan = to_mission_plan(sp.result.steps, base_);
      const Realised real = realise_timed(c);
      const std::optional<double>& cost = real.operation_time_s;
      sp.total_operation_time_s = cost;
      result.sub_plans.push_back(sp);
      if (real.covered) {
        c.cost = *cost;
        best = std::move(c);
      } else {
        // The next problem must ask for more than this plan credited in the linearised model (its total_width),
        // by the full model's deficit: adding only the deficit to the margin let a plan whose linearised credit
        // exceeded the widened width by more than that come back unchanged three times (found by
        // tests/bench/random_missions.py: 0.67 m short of 3857.93 m after margins of 3.5 m, with a swath of 482 m).
        const double deficit = c.real.area_width_m - c.real.credited_width_m;
        double linear_excess = 0.0;  // the plan's linearised credit beyond the width asked for
        const verify::ValidationResult replay =
            verify::validate(model::survey_domain(sp.options), problem, sp.result.steps);
        if (replay.valid && !replay.trace.empty()) {
          const auto credit = replay.trace.back().value(verify::GroundName{"total_width", {}});
          const auto asked = replay.trace.back().value(verify::GroundName{"area_width", {}});
          if (credit && asked) linear_excess = std::max(0.0, credit->to_double() - asked->to_double());
        }
        margin += std::max(0.5, linear_excess + deficit + 0.5);
        // A plan that flew every leg cannot credit more with the same legs: the re-plan gets one more equidistant
        // leg (the widened problem was otherwise unsolvable although one more leg covers it).
        if (!cells_ && count(c.plan).legs >= static_cast<int>(base_.legs.size())) {
          result.initial = with_spare_leg(result.initial, m_);
          base_ = result.initial.layout;
        }
        // Over cells: one more leg in every cell of which the realised bands left more than 1 m^2 uncovered (the
        // cells' legs are all asked for, so a wider width alone cannot add one).
        if (cells_) {
          // What is not to be imaged counts as imaged: a spanning cell's outline holds the piece's holes and zones.
          const CoverageCheck coverage = check_coverage(m_, c.real);
          short_uncovered_m2 = coverage.uncovered_m2;
          generator::Region swaths = swath_region(coverage);
          for (const generator::SurveyArea& z : generator::grown_no_go(m_)) swaths.push_back({z.outline, {}});
          for (const generator::SurveyArea& a : m_.areas) {
            for (const generator::Polygon2& h : a.holes) swaths.push_back({h, {}});
          }
          extra_cell_legs.resize(base_.cells.size(), 0);
          bool more = false;
          // Where no cell has more than 1 m^2 left, the cell with the most (a residue the widened width alone does
          // not image: random areas 005 and 012, 0.02 and 0.004 m^2 left after four attempts).
          std::size_t most = base_.cells.size();
          double most_m2 = 0.0;
          for (std::size_t i = 0; i < base_.cells.size(); ++i) {
            const double left_m2 = generator::difference_area_m2({{base_.cells[i].outline, {}}}, swaths);
            if (left_m2 > 1.0) {
              ++extra_cell_legs[i];
              more = true;
            }
            if (left_m2 > most_m2) {
              most_m2 = left_m2;
              most = i;
            }
          }
          if (!more && most < base_.cells.size() && most_m2 > 1e-6) {
            ++extra_cell_legs[most];
            more = true;
          }
          if (more) {
            result.initial = with_extra_cell_legs(result.initial, m_, extra_cell_legs);
            base_ = result.initial.layout;
          }
        }
        short_credit_m = c.real.credited_width_m;
        base_width_m = c.real.area_width_m;
        if (attempt == attempts - 1) {
          c.cost = cost.value_or(0.0);
          best = std::move(c);  // reported as invalid below
        }
      }
    }
    result.sub_plans.back().chosen = true;
    if (!best->real.validation || !best->real.validation->valid || !covered(best->real)) {
      // Three attempts (four over cells) and the full model still credits less than the area's width (or, over cells,
      // does not cover): no plan to output. Returned as Planned, this reached plan's "every output passed the
      // validator" check and exited 3 as an internal error (found by tests/bench/random_missions.py).
      result.status = SystemResult::Status::Infeasible;
      result.explanation =
          !covered(best->real) && cells_
              ? "no plan covers the area's cells in the full model: the plan's bands, re-packed in each cell, leave " +
                    metres(check_coverage(m_, best->real).uncovered_m2) +
                    " m^2 of the region uncovered (docs/mission-format.md, \"One problem\")"
          : !covered(best->real)
              ? "no plan covers the area in the full model: after re-planning the initial problem with width margins "
                "up to " +
                    metres(margin) + " m, the plan covers " + metres(best->real.credited_width_m) + " of " +
                    metres(best->real.area_width_m) +
                    " m (run-in and run-out of 2u per leg and the growth on the real moves; the linearised problem is "
                    "optimistic)"
              : "the plan of the initial problem, realised in the full model, fails the exact validator: " +
                    (best->real.validation ? best->real.validation->summary() : std::string("not validated"));
      result.planning_time_s = seconds_since(start_);
      return result;
    }

    // Algorithm 3.1, lines 3-7.
    std::size_t processed = 0;
    // The time the previous variant took: the next one is started only if it fits. Before the first variant, its
    // least possible time: the shortest search slot plus the uninterruptible realisation and coverage check (a
    // 59-leg mission at a 1 s limit overran by 18 % when the first variant was started unestimated).
    double last_variant_s = kShortestSearchSlotS + realise_s_;
    const std::size_t workers =
        o_.workers > 0 ? o_.workers : std::max<std::size_t>(1, std::thread::hardware_concurrency());
    if (o_.iterate && !cells_ && operation_time_s(best->real)) {
      for (int iteration = 1; iteration <= o_.max_iterations; ++iteration) {
        const auto& visits = best->plan.visits;
        std::size_t j = processed;
        while (j < visits.size() && !reduces_uncertainty(visits[j].move)) ++j;
        if (j >= visits.size()) break;
        if (seconds_since(start_) + last_variant_s > 0.95 * o_.time_limit_s) {
          result.stopped_by_time = true;
          say("time limit reached: the iteration stops before the action at visit " + std::to_string(j));
          break;
        }
        result.iterations = iteration;
        // The variants of section 5-3 (the fix as planned, one transit earlier, one later), and the other
        // uncertainty-reducing actions at the same place: the initial problem's layout is not the final one, so the
        // linearised costs that chose a GPS fix or a revisit area may rank them differently in the full model.
        struct Variant {
          std::size_t at;
          MoveKind kind;
          std::string via, name;
        };
        const Visit& action = visits[j];
        std::vector<Variant> variants = {{j, action.move, action.via, "as planned"}};
        if (action.move == MoveKind::Gps) {
          if (j >= 1) variants.push_back({j - 1, MoveKind::Gps, "", "one transit earlier"});
          if (j + 1 < visits.size() && action.surveyed)
            variants.push_back({j + 1, MoveKind::Gps, "", "one transit later"});
        } else if (m_.gps.allowed) {
          variants.push_back({j, MoveKind::Gps, "", "a GPS fix instead"});
        }
        for (const generator::RevisitArea& a : areas_.revisit) {
          if (action.move == MoveKind::Revisit && a.name == action.via) continue;
          variants.push_back({j, MoveKind::Revisit, a.name, "revisit " + a.name + " instead"});
        }
        // The variants are independent Task Planner calls: they run on the workers at once and are merged in their
        // order, so the choice (the cheapest, the first of equals) and the certificate's order do not depend on how
        // many ran together. A variant starts only while the time left fits the longest one so far.
        std::vector<VariantOutcome> outcomes(variants.size());
        std::mutex guard;  // last_variant_s and the progress messages
        std::atomic<std::size_t> next{0};
        std::exception_ptr failure;  // the first exception of a worker, rethrown here after the join
        const auto work = [&] {
          for (std::size_t i = next++; i < variants.size(); i = next++) try {
              const Variant& v = variants[i];
              const std::string label = "iteration " + std::to_string(iteration) + ": " + to_string(action.move) + " " +
                                        v.name + " (visit " + std::to_string(v.at + 1) + ")";
              {
                const std::lock_guard<std::mutex> lock(guard);
                if (i > 0 && seconds_since(start_) + last_variant_s > 0.95 * o_.time_limit_s) continue;
                say("planning " + label);
              }
              const auto variant_start = Clock::now();
              outcomes[i] = variant(best->plan, j, v.at, v.kind, v.via, label, workers);
              outcomes[i].ran = true;
              const std::lock_guard<std::mutex> lock(guard);
              last_variant_s = seconds_since(variant_start);
            } catch (...) {
              const std::lock_guard<std::mutex> lock(guard);
              if (!failure) failure = std::current_exception();
              next = variants.size();
            }
        };
        std::vector<std::thread> threads;
        for (std::size_t w = 1; w < std::min(workers, variants.size()); ++w)
          threads.emplace_back([&] {
            work();
            planner::release_thread_lp_environment();  // GLPK's per-thread environment ends with the thread
          });
        work();
        for (std::thread& t : threads) t.join();
        if (failure) std::rethrow_exception(failure);
        std::optional<Candidate> chosen;
        std::size_t chosen_sub = 0;
        for (VariantOutcome& outcome : outcomes) {
          if (!outcome.ran) {
            result.stopped_by_time = true;
            say("time limit reached: the remaining variants at visit " + std::to_string(j + 1) + " are not planned");
            break;
          }
          realise_s_ = std::max(realise_s_, outcome.realise_s);
          for (SubPlan& sp : outcome.sub_plans) {
            result.stopped_by_memory = result.stopped_by_memory || sp.result.memory_limited;
            result.sub_plans.push_back(std::move(sp));
          }
          if (outcome.candidate && (!chosen || outcome.candidate->cost < chosen->cost)) {
            chosen = std::move(outcome.candidate);
            chosen_sub = result.sub_plans.size() - 1;
          }
        }
        if (chosen && chosen->cost < best->cost - 1e-9) {
          result.sub_plans[chosen_sub].chosen = true;
          processed = chosen->fix_visit + 1;
          best = std::move(chosen);
        } else {
          processed = j + 1;  // the plan as it is stays the cheapest
        }
      }
    }

    result.plan = best->plan;
    result.final = std::move(best->real);
    result.status = SystemResult::Status::Planned;
    result.planning_time_s = seconds_since(start_);
    say("planned");
    return result;
  }

 private:
  void say(const std::string& s) const {
    if (o_.progress) o_.progress(s);
  }

  struct Realised {
    std::optional<double> operation_time_s;
    bool covered = false;  // it has an operation time and its shrunk swaths cover the area
    double seconds = 0.0;  // the realisation and coverage check took
  };
  // Realises c.plan in the full model and checks its coverage; that time is uninterruptible work which later searches
  // leave room for (realise_s_, which the caller updates: variants run beside each other).
  Realised realise_measured(Candidate& c) const {
    const auto begin = Clock::now();
    c.real = cells_ ? realise_cells(m_, base_, areas_, c.plan) : realise(m_, base_, areas_, c.plan);
    Realised r{operation_time_s(c.real)};
    r.covered = r.operation_time_s && covered(c.real);
    r.seconds = seconds_since(begin);
    return r;
  }
  Realised realise_timed(Candidate& c) {
    const Realised r = realise_measured(c);
    realise_s_ = std::max(realise_s_, r.seconds);
    return r;
  }

  // Cells: the geometric check over the real region (the sum of the bands says nothing about where the gaps are);
  // the rectangle: the bands' sum, which its packing turns into coverage (full_model.hpp).
  bool covered(const Realisation& r) const { return cells_ ? check_coverage(m_, r).covered : covers(r); }

  MemoryBudget search_memory() const {
    return {o_.search_memory_bytes, o_.process_memory_limit_bytes, o_.resident_bytes};
  }

  void widen(model::Problem& problem, double margin) const {
    const int d = m_.parameters.decimals;
    for (model::FluentValue& v : problem.initial_values) {
      if (v.fluent.function == "area_width")
        v.value = generator::to_number(generator::round_up(v.value.value() + margin, d), d);
    }
  }

  // What one variant's Task Planner calls produced, merged by run() in the variants' order.
  struct VariantOutcome {
    bool ran = false;
    std::optional<Candidate> candidate;
    std::vector<SubPlan> sub_plans;
    double realise_s = 0.0;  // its longest realisation + coverage check
  };

  // The plan with a forced action of `kind` (through `via`) at visit f (the plan's action was at visit j), the
  // rest re-planned. Runs beside the other variants of its iteration (`sharing` at once): it reads the system's
  // state and writes only its outcome; each search gets its share of the memory.
  VariantOutcome variant(const MissionPlan& plan, std::size_t j, std::size_t f, MoveKind kind, const std::string& via,
                         const std::string& label, std::size_t sharing) const {
    VariantOutcome out;
    MissionPlan prefix = take(plan, f);
    for (std::size_t i = j; i < prefix.visits.size(); ++i) {
      if (i == j) prefix.visits[i].move = MoveKind::Transit;  // the fix moves later: a plain transit here
    }
    for (const Visit& v : prefix.visits) {
      if (!v.surveyed) return out;
    }
    double mean = 0.0;
    for (double a : prefix.leg_across) mean += a;
    const bool first_side =
        prefix.leg_across.empty() || mean / static_cast<double>(prefix.leg_across.size()) < base_.area_width_m / 2.0;
    RealiseOptions ro;
    ro.pack = Realisation::Pack::Side;
    ro.from_first_side = first_side;
    ro.validate = false;
    const Realisation pre = realise(m_, base_, areas_, prefix, ro);
    MemoryBudget memory = search_memory();
    memory.search_bytes /= std::max<std::size_t>(1, sharing);
    double margin = 0.0;
    for (int attempt = 0; attempt < 2; ++attempt) {
      auto sub = make_sub_problem(m_, base_, pre, first_side, kind, kind == MoveKind::Revisit ? via : "", margin, 1);
      if (!sub) return out;
      SubPlan sp;
      sp.label = label + (attempt > 0 ? ", width margin" : "");
      sp.problem = sub->problem;
      sp.options = sub->options;
      const double left = o_.time_limit_s - seconds_since(start_);
      // A quarter of what is left, but never past the point where the realisation after it would pass the limit.
      const double slot = std::min(std::clamp(left / 4.0, kShortestSearchSlotS, 0.25 * o_.time_limit_s),
                                   std::max(0.02, 0.95 * left - realise_s_));
      sp.result =
          plan_task(model::survey_domain(sub->options), sub->problem, slot, memory, o_.check_optimality_certificates);
      if (sp.result.status != TaskPlanResult::Status::Solved) {
        out.sub_plans.push_back(sp);
        return out;
      }
      Candidate c;
      c.plan = concatenate(prefix, to_mission_plan(sp.result.steps, sub->layout));
      c.fix_visit = f;
      const Realised real = realise_measured(c);
      out.realise_s = std::max(out.realise_s, real.seconds);
      sp.total_operation_time_s = real.operation_time_s;
      out.sub_plans.push_back(sp);
      if (real.covered) {
        c.cost = *real.operation_time_s;
        out.candidate = std::move(c);
        return out;
      }
      margin += std::max(0.5, c.real.area_width_m - c.real.credited_width_m + 0.5);
    }
    return out;
  }

  // A variant's Task Planner gets at least this much time, unless the limit is nearer.
  static constexpr double kShortestSearchSlotS = 0.1;
  const Mission& m_;
  const SystemOptions& o_;
  double realise_s_ = 0.0;  // the longest realisation + coverage check so far: uninterruptible work after a search
  MissionAreas areas_;
  Clock::time_point start_;
  generator::SurveyLayout base_;
  bool cells_ = false;
};

}  // namespace

SystemResult plan_mission(const Mission& mission, const SystemOptions& options) {
  return System(mission, options).run();
}

}  // namespace auvplan::system
