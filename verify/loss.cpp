#include "verify/loss.hpp"

#include <chrono>
#include <map>

#include "verify/deadlock.hpp"
#include "verify/ground_encoder.hpp"
#include "verify/z3_run.hpp"

namespace auvplan::verify {

std::string to_string(LossResult::Status s) {
  switch (s) {
    case LossResult::Status::LossFree: return "loss_free";
    case LossResult::Status::Lost: return "lost";
    case LossResult::Status::Unknown: return "unknown";
  }
  return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;

Rational rational_of(const z3::expr& v) {
  const std::string s = Z3_get_numeral_string(v.ctx(), v);
  const auto slash = s.find('/');
  if (slash == std::string::npos) return Rational::fraction(s, "1");
  return Rational::fraction(s.substr(0, slash), s.substr(slash + 1));
}

z3::expr real(z3::context& ctx, const Rational& r) {
  const std::string den = r.denominator();
  return ctx.real_val((den == "1" ? r.numerator() : r.numerator() + "/" + den).c_str());
}

std::vector<std::string> names(const model::GroundTask& task, const std::vector<int>& ids) {
  std::vector<std::string> out;
  for (int id : ids) out.push_back(task.actions[static_cast<std::size_t>(id)].to_string());
  return out;
}

// A concrete state of the option's task.
struct ConcreteState {
  std::vector<bool> truth;
  std::vector<Rational> values;
};

// The option's plans of at most k steps from a concrete state: "is there one with metric <= c?".
struct OptionFrom {
  z3::context ctx;
  detail::GroundEncoder enc;
  z3::solver solver;
  z3::expr cost;
  int k;
  OptionFrom(const model::GroundTask& task, const ConcreteState& s, int bound)
      : enc(ctx, task, true), solver(ctx), cost(ctx.real_val(0)), k(bound) {
    for (std::size_t p = 0; p < s.truth.size(); ++p) {
      const z3::expr x = enc.proposition(static_cast<int>(p), 0);
      solver.add(s.truth[p] ? x : !x);
    }
    for (std::size_t v = 0; v < s.values.size(); ++v)
      solver.add(enc.variable(static_cast<int>(v), 0) == real(ctx, s.values[v]));
    for (int t = 0; t < k; ++t) solver.add(enc.transition(t));
    solver.add(enc.goal(k));
    cost = enc.metric(k);
  }
};

}  // namespace

LossResult check_loss(const model::GroundTask& original, const model::GroundTask& option, const LossOptions& options) {
  const auto start = Clock::now();
  LossResult r;
  auto finish = [&]() {
    r.time_s = std::chrono::duration<double>(Clock::now() - start).count();
    return r;
  };
  // Bounds: by default the execution-length bounds, so that every reachable state and every suffix is covered.
  std::optional<int> prefix = options.prefix_bound >= 0 ? std::optional<int>(options.prefix_bound)
                                                        : execution_length_bound(option, options.max_depth,
                                                                                 options.timeout_ms);
  std::optional<int> suffix = options.suffix_bound >= 0 ? std::optional<int>(options.suffix_bound)
                                                        : execution_length_bound(original, options.max_depth,
                                                                                 options.timeout_ms);
  if (!prefix || !suffix) {
    r.reason = "no execution-length bound within " + std::to_string(options.max_depth) + " steps; give the bounds";
    return finish();
  }
  r.prefix_bound = *prefix;
  r.suffix_bound = *suffix;
  r.global = options.prefix_bound < 0 && options.suffix_bound < 0;
  const int J = *prefix, K = *suffix;

  z3::context ctx;
  detail::GroundEncoder pre(ctx, option, true, "option.");
  detail::GroundEncoder suf(ctx, original, true, "original.");
  z3::solver candidates(ctx);
  candidates.add(pre.initial());
  for (int t = 0; t < J; ++t) candidates.add(pre.transition(t));
  // The original suffix starts in the projection of the option's state J.
  std::map<std::string, int> option_props, option_vars;
  for (std::size_t p = 0; p < option.propositions.size(); ++p) option_props[option.propositions[p]] = static_cast<int>(p);
  for (std::size_t v = 0; v < option.numeric_variables.size(); ++v)
    option_vars[option.numeric_variables[v]] = static_cast<int>(v);
  {
    std::vector<bool> initially(original.propositions.size(), false);
    for (int p : original.initial_true) initially.at(static_cast<std::size_t>(p)) = true;
    for (std::size_t p = 0; p < original.propositions.size(); ++p) {
      const z3::expr x = suf.proposition(static_cast<int>(p), 0);
      const auto it = option_props.find(original.propositions[p]);
      if (it != option_props.end()) candidates.add(x == pre.proposition(it->second, J));
      else candidates.add(initially[p] ? x : !x);
    }
    for (std::size_t v = 0; v < original.numeric_variables.size(); ++v) {
      const z3::expr x = suf.variable(static_cast<int>(v), 0);
      const auto it = option_vars.find(original.numeric_variables[v]);
      if (it != option_vars.end()) {
        candidates.add(x == pre.variable(it->second, J));
      } else if (v < original.initial_values.size() && original.initial_values[v]) {
        candidates.add(x == real(ctx, Rational(*original.initial_values[v])));
      }
    }
  }
  for (int t = 0; t < K; ++t) candidates.add(suf.transition(t));
  candidates.add(suf.goal(K));
  const z3::expr claimed = suf.metric(K);
  const z3::expr claimed_from = suf.metric(0);

  // The suffix itself, replayed by name under the option from s, is the first option plan to try: a candidate
  // needs a suffix the option does not allow as it is (or that costs more under it). For an option that only
  // strengthens preconditions this leaves the suffixes through a forbidden step, and the refinement below has
  // little left to do.
  {
    detail::GroundEncoder mirror(ctx, option, true, "mirror.");
    std::map<std::string, std::vector<int>> by_name;  // option actions of one name (one per precondition alternative)
    for (std::size_t b = 0; b < option.actions.size(); ++b)
      by_name[option.actions[b].to_string()].push_back(static_cast<int>(b));
    for (std::size_t p = 0; p < option.propositions.size(); ++p)
      candidates.add(mirror.proposition(static_cast<int>(p), 0) == pre.proposition(static_cast<int>(p), J));
    for (std::size_t v = 0; v < option.numeric_variables.size(); ++v)
      candidates.add(mirror.variable(static_cast<int>(v), 0) == pre.variable(static_cast<int>(v), J));
    z3::expr_vector works(ctx);
    const int original_end = static_cast<int>(original.actions.size());
    const int option_end = static_cast<int>(option.actions.size());
    for (int t = 0; t < K; ++t) {
      // The mirror chooses the first option action of the suffix step's name (effects are the same for all).
      std::vector<z3::expr_vector> ties;  // (copies of one expr_vector would share its contents)
      for (std::size_t b = 0; b < option.actions.size(); ++b) ties.emplace_back(ctx);
      z3::expr_vector unmatched(ctx);
      for (int a = 0; a < original_end; ++a) {
        const auto it = by_name.find(original.actions[static_cast<std::size_t>(a)].to_string());
        if (it == by_name.end()) {
          unmatched.push_back(suf.chooses(a, t));
          continue;
        }
        ties[static_cast<std::size_t>(it->second.front())].push_back(suf.chooses(a, t));
        z3::expr_vector alternatives(ctx);
        for (int b : it->second) alternatives.push_back(mirror.applicable(b, t));
        works.push_back(z3::implies(suf.chooses(a, t), z3::mk_or(alternatives)));
      }
      for (int b = 0; b < option_end; ++b)
        candidates.add(mirror.chooses(b, t) == z3::mk_or(ties[static_cast<std::size_t>(b)]));
      candidates.add(mirror.chooses(option_end, t) == (suf.chooses(original_end, t) || z3::mk_or(unmatched)));
      works.push_back(!z3::mk_or(unmatched));
      candidates.add(mirror.update(t));
    }
    works.push_back(mirror.goal(K));
    works.push_back(mirror.metric(K) <= claimed);
    candidates.add(!z3::mk_and(works));
  }

  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    r.iterations = iteration;
    const detail::SolverAnswer a = detail::run_solver(candidates, options.timeout_ms);
    if (a.result == z3::unsat) {
      r.status = LossResult::Status::LossFree;
      r.smt2 = "; auvplan loss check: a state within " + std::to_string(J) + " option steps and an original suffix of "
               "at most " + std::to_string(K) + " steps that no learnt option plan matches (unsat = loss-free, " +
               std::to_string(iteration - 1) + " option plans learnt)\n" + candidates.to_smt2();
      return finish();
    }
    if (a.result == z3::unknown) {
      r.reason = "candidate query: " + a.reason;
      return finish();
    }
    const z3::model m = candidates.get_model();
    ConcreteState s;
    for (std::size_t p = 0; p < option.propositions.size(); ++p)
      s.truth.push_back(m.eval(pre.proposition(static_cast<int>(p), J), true).is_true());
    for (std::size_t v = 0; v < option.numeric_variables.size(); ++v)
      s.values.push_back(rational_of(m.eval(pre.variable(static_cast<int>(v), J), true)));
    const Rational c = rational_of(m.eval(claimed, true));

    OptionFrom from(option, s, K);
    from.solver.push();
    from.solver.add(from.cost <= real(from.ctx, c));
    const detail::SolverAnswer b = detail::run_solver(from.solver, options.timeout_ms);
    if (b.result == z3::unknown) {
      r.reason = "option query: " + b.reason;
      return finish();
    }
    if (b.result == z3::sat) {
      // Learn: this action sequence does not work from the candidate state, or costs more than its suffix.
      const std::vector<int> sigma = from.enc.plan(from.solver.get_model(), K);
      detail::GroundEncoder lemma(ctx, option, false, "learnt" + std::to_string(iteration) + ".");
      for (std::size_t p = 0; p < option.propositions.size(); ++p)
        candidates.add(lemma.proposition(static_cast<int>(p), 0) == pre.proposition(static_cast<int>(p), J));
      for (std::size_t v = 0; v < option.numeric_variables.size(); ++v)
        candidates.add(lemma.variable(static_cast<int>(v), 0) == pre.variable(static_cast<int>(v), J));
      z3::expr_vector works(ctx);
      for (std::size_t t = 0; t < sigma.size(); ++t) {
        const int step = static_cast<int>(t);
        candidates.add(lemma.apply(sigma[t], step));
        works.push_back(lemma.applicable(sigma[t], step));
      }
      const int n = static_cast<int>(sigma.size());
      works.push_back(lemma.goal(n));
      works.push_back((option.metric ? lemma.metric(n) : ctx.real_val(n)) <= claimed);
      candidates.add(!z3::mk_and(works));
      continue;
    }
    // No option plan from s as cheap as the original suffix: the counterexample.
    r.status = LossResult::Status::Lost;
    r.option_prefix = names(option, pre.plan(m, J));
    r.original_suffix = names(original, suf.plan(m, K));
    r.original_cost = c - rational_of(m.eval(claimed_from, true));
    for (std::size_t p = 0; p < option.propositions.size(); ++p)
      if (s.truth[p]) r.state_true.push_back(option.propositions[p]);
    for (std::size_t v = 0; v < option.numeric_variables.size(); ++v)
      r.state_values.emplace_back(option.numeric_variables[v], s.values[v]);
    // The option's cheapest plan from s, by descent: each plan found is followed by "strictly cheaper".
    from.solver.pop();
    for (int round = 0; round < 100; ++round) {
      const detail::SolverAnswer d = detail::run_solver(from.solver, options.timeout_ms);
      if (d.result != z3::sat) break;
      const z3::model om = from.solver.get_model();
      const Rational cost = rational_of(om.eval(from.cost, true));
      r.option_plan = names(option, from.enc.plan(om, K));
      r.option_cost = cost - rational_of(om.eval(from.enc.metric(0), true));
      from.solver.add(from.cost < real(from.ctx, cost));
    }
    return finish();
  }
  r.reason = "no answer after " + std::to_string(options.max_iterations) + " refinement rounds";
  return finish();
}

}  // namespace auvplan::verify
