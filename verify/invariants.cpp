#include "verify/invariants.hpp"

#include <chrono>
#include <functional>

#include "verify/lifted_encoder.hpp"
#include "verify/z3_run.hpp"

namespace auvplan::verify {

namespace {

using detail::Bindings;
using detail::LiftedEncoder;

std::vector<model::Condition> conditions_of(const NamedConditions& a, const NamedConditions& b) {
  std::vector<model::Condition> out;
  for (const auto* list : {&a, &b})
    for (const auto& n : *list) out.push_back(n.condition);
  return out;
}

// Every predicate and fluent on every tuple of elements, before (and after) the action.
Counterexample decode(const LiftedEncoder& enc, const z3::model& m, const detail::StateView& before,
                      const detail::StateView* after, const Bindings& parameters,
                      const std::vector<std::string>& parameter_order, std::size_t limit) {
  z3::context& ctx = enc.ctx();
  Counterexample cx;
  std::vector<std::pair<z3::sort, z3::expr_vector>> elements;
  for (const z3::sort& s : enc.sorts()) {
    z3::expr_vector elems(ctx);
    if (enc.closed_world()) {
      for (const auto& [name, o] : enc.objects())
        if (z3::eq(o.get_sort(), s)) elems.push_back(o);
    } else {
      for (unsigned i = 0; i < Z3_model_get_num_sorts(ctx, m); ++i)
        if (z3::eq(z3::sort(ctx, Z3_model_get_sort(ctx, m, i)), s))
          elems = z3::expr_vector(ctx, Z3_model_get_sort_universe(ctx, m, s));
    }
    SortUniverse u{s.name().str(), {}};
    for (const z3::expr& e : elems) u.elements.push_back(detail::value_text(e));
    cx.universes.push_back(u);
    elements.emplace_back(s, elems);
  }
  auto elements_of = [&](const z3::sort& s) {
    for (const auto& [sort, elems] : elements)
      if (z3::eq(sort, s)) return elems;
    return z3::expr_vector(ctx);
  };
  for (const auto& p : parameter_order)
    cx.arguments.push_back({p, {}, detail::value_text(m.eval(parameters.at(p), true)), ""});
  if (!enc.closed_world())
    for (const auto& [name, o] : enc.objects())
      cx.arguments.push_back({name, {}, detail::value_text(m.eval(o, true)), ""});

  // Enumerate argument tuples of a declaration and report f(tuple) in both states.
  auto report = [&](const std::string& name, const z3::func_decl& decl,
                    const std::function<z3::expr(const detail::StateView&, const z3::expr_vector&)>& read,
                    bool dynamic) {
    std::vector<z3::expr_vector> domains;
    for (unsigned i = 0; i < decl.arity(); ++i) domains.push_back(elements_of(decl.domain(i)));
    std::vector<unsigned> index(decl.arity(), 0);
    for (const auto& d : domains)
      if (d.empty()) return;
    while (true) {
      if (cx.values.size() >= limit) {
        cx.truncated = true;
        return;
      }
      z3::expr_vector args(ctx);
      CounterexampleValue v{name, {}, "", ""};
      for (unsigned i = 0; i < index.size(); ++i) {
        args.push_back(domains[i][static_cast<int>(index[i])]);
        v.arguments.push_back(detail::value_text(domains[i][static_cast<int>(index[i])]));
      }
      v.before = detail::value_text(m.eval(read(before, args), true));
      if (after) v.after = dynamic ? detail::value_text(m.eval(read(*after, args), true)) : v.before;
      cx.values.push_back(std::move(v));
      std::size_t k = 0;
      while (k < index.size() && ++index[k] == domains[k].size()) index[k++] = 0;
      if (k == index.size()) return;
    }
  };
  for (const auto& [type, decl] : enc.memberships())
    report("type." + type, decl,
           [&, d = decl](const detail::StateView&, const z3::expr_vector& a) { return d(a); }, false);
  for (const auto& p : enc.domain().predicates)
    report(p.name, enc.predicate(p.name),
           [&](const detail::StateView& s, const z3::expr_vector& a) { return s.atom(p.name, a); },
           !enc.is_static_predicate(p.name));
  for (const auto& f : enc.domain().functions)
    report(f.name, enc.function(f.name),
           [&](const detail::StateView& s, const z3::expr_vector& a) { return s.fluent(f.name, a); },
           !enc.is_static_function(f.name));
  return cx;
}

std::string header(const Obligation& o) {
  std::string s = "; auvplan obligation " + o.name + "\n";
  if (o.kind == Obligation::Kind::Preservation)
    s += "; claim: action '" + o.action + "' preserves invariant '" + o.invariant +
         "' (under the assumptions and all invariants)\n";
  else
    s += "; claim: '" + o.invariant + "' holds in the initial state of the problem\n";
  s += "; the script asserts the negation: unsat = proven, sat = refuted\n";
  return s;
}

ObligationResult finish(Obligation o, z3::solver& solver, bool check, const ProofOptions& options,
                        const std::function<Counterexample(const z3::model&)>& decoder) {
  o.smt2 = header(o) + solver.to_smt2();
  ObligationResult r;
  r.obligation = std::move(o);
  if (!check) return r;
  const detail::SolverAnswer a = detail::run_solver(solver, options.timeout_ms);
  r.time_s = a.time_s;
  r.reason = a.reason;
  if (a.result == z3::unsat) {
    r.verdict = Verdict::Proven;
    // Vacuity: are the hypotheses alone (without the negated claim, asserted last after a push) satisfiable?
    solver.pop();
    r.vacuous = detail::run_solver(solver, options.timeout_ms).result == z3::unsat;
    return r;
  }
  if (a.result == z3::sat) {
    r.verdict = Verdict::Refuted;
    r.counterexample = decoder(solver.get_model());
  }
  return r;
}

ObligationResult preservation(const model::Domain& domain, const NamedConditions& invariants,
                              const NamedConditions& assumptions, std::size_t target, const model::Action& action,
                              bool check, const ProofOptions& options) {
  z3::context ctx;
  const LiftedEncoder enc(ctx, domain, conditions_of(invariants, assumptions));
  const detail::SymbolicState pre(enc);
  const Bindings params = enc.parameters(action);
  z3::solver solver(ctx);
  for (const z3::expr& a : enc.axioms()) solver.add(a);
  for (const auto& a : assumptions) solver.add(enc.condition(a.condition, pre, {}));
  for (const auto& i : invariants) solver.add(enc.condition(i.condition, pre, {}));
  std::vector<std::string> order;
  for (const auto& p : action.parameters) {
    if (const z3::expr g = enc.member(params.at(p.name), p.types); !g.is_true()) solver.add(g);
    order.push_back(p.name);
  }
  std::vector<z3::expr> divisors;
  enc.collect_divisors(&divisors);
  solver.add(enc.condition(action.precondition, pre, params));
  const detail::SuccessorState post(enc, pre, action, params);
  enc.collect_divisors(nullptr);
  for (const z3::expr& d : divisors) solver.add(d != 0);
  solver.push();
  solver.add(!enc.condition(invariants.at(target).condition, post, params));
  const std::string& name = invariants[target].name;
  Obligation o{name + "/" + action.name, Obligation::Kind::Preservation, name, action.name, ""};
  return finish(std::move(o), solver, check, options, [&](const z3::model& m) {
    return decode(enc, m, pre, &post, params, order, options.max_counterexample_values);
  });
}

// The problem's values, with the fluents it leaves undefined free, can be completed to satisfy every assumption
// (then the lifted proofs apply: an action reading an undefined fluent cannot run, so the problem behaves as a
// subset of that completion). The script asserts the assumptions: sat = holds; unsat = the reason names the
// assumptions that conflict with the problem (an unsat core).
ObligationResult assumptions_hold(const model::Domain& domain, const model::Problem& problem,
                                  const NamedConditions& invariants, const NamedConditions& assumptions, bool check,
                                  const ProofOptions& options) {
  z3::context ctx;
  const LiftedEncoder enc(ctx, domain, conditions_of(invariants, assumptions), &problem);
  const detail::InitialState init(enc, problem);
  z3::solver solver(ctx);
  for (const z3::expr& a : enc.axioms()) solver.add(a);
  std::vector<z3::expr> claims;
  for (const auto& a : assumptions) claims.push_back(enc.condition(a.condition, init, {}));
  for (const auto& c : claims) solver.add(c);
  Obligation o{"assumptions/init", Obligation::Kind::Initialisation, "assumptions", "", "", "sat"};
  o.smt2 = "; auvplan obligation assumptions/init\n"
           "; claim: the problem's values (undefined fluents free) satisfy every assumption\n"
           "; the script asserts the assumptions: sat = proven, unsat = refuted\n" +
           solver.to_smt2();
  ObligationResult r;
  r.obligation = std::move(o);
  if (!check) return r;
  const detail::SolverAnswer a = detail::run_solver(solver, options.timeout_ms);
  r.time_s = a.time_s;
  r.reason = a.reason;
  if (a.result == z3::sat) r.verdict = Verdict::Proven;
  if (a.result == z3::unsat) {
    r.verdict = Verdict::Refuted;
    z3::solver tracked(ctx);
    for (const z3::expr& x : enc.axioms()) tracked.add(x);
    z3::expr_vector literals(ctx);
    for (std::size_t i = 0; i < claims.size(); ++i) {
      const z3::expr p = ctx.bool_const(assumptions[i].name.c_str());
      tracked.add(z3::implies(p, claims[i]));
      literals.push_back(p);
    }
    if (detail::run_solver(tracked, options.timeout_ms, literals).result == z3::unsat) {
      r.reason = "the problem contradicts:";
      for (const z3::expr& c : tracked.unsat_core()) r.reason += " " + c.decl().name().str();
    }
  }
  return r;
}

// Invariant `target` holds in the problem's initial state, for every completion satisfying the assumptions.
ObligationResult initialisation(const model::Domain& domain, const model::Problem& problem,
                                const NamedConditions& invariants, const NamedConditions& assumptions,
                                std::size_t target, bool check, const ProofOptions& options) {
  z3::context ctx;
  const LiftedEncoder enc(ctx, domain, conditions_of(invariants, assumptions), &problem);
  const detail::InitialState init(enc, problem);
  z3::solver solver(ctx);
  for (const z3::expr& a : enc.axioms()) solver.add(a);
  const model::NamedCondition& claim = invariants.at(target);
  for (const auto& a : assumptions) solver.add(enc.condition(a.condition, init, {}));
  solver.push();
  solver.add(!enc.condition(claim.condition, init, {}));
  Obligation o{claim.name + "/init", Obligation::Kind::Initialisation, claim.name, "", ""};
  return finish(std::move(o), solver, check, options, [&](const z3::model& m) {
    return decode(enc, m, init, nullptr, {}, {}, options.max_counterexample_values);
  });
}

std::vector<ObligationResult> all_preservation(const model::Domain& d, const NamedConditions& inv,
                                               const NamedConditions& ass, bool check, const ProofOptions& opt) {
  std::vector<ObligationResult> out;
  for (std::size_t i = 0; i < inv.size(); ++i)
    for (const auto& a : d.actions) out.push_back(preservation(d, inv, ass, i, a, check, opt));
  return out;
}

std::vector<ObligationResult> all_initialisation(const model::Domain& d, const model::Problem& p,
                                                 const NamedConditions& inv, const NamedConditions& ass, bool check,
                                                 const ProofOptions& opt) {
  std::vector<ObligationResult> out;
  if (!ass.empty()) out.push_back(assumptions_hold(d, p, inv, ass, check, opt));
  for (std::size_t i = 0; i < inv.size(); ++i) out.push_back(initialisation(d, p, inv, ass, i, check, opt));
  return out;
}

std::vector<Obligation> obligations_of(std::vector<ObligationResult> results) {
  std::vector<Obligation> out;
  for (auto& r : results) out.push_back(std::move(r.obligation));
  return out;
}

}  // namespace

std::vector<Obligation> preservation_obligations(const model::Domain& domain, const NamedConditions& invariants,
                                                 const NamedConditions& assumptions) {
  return obligations_of(all_preservation(domain, invariants, assumptions, false, {}));
}

std::vector<ObligationResult> prove_preservation(const model::Domain& domain, const NamedConditions& invariants,
                                                 const NamedConditions& assumptions, const ProofOptions& options) {
  return all_preservation(domain, invariants, assumptions, true, options);
}

std::vector<Obligation> initialisation_obligations(const model::Domain& domain, const model::Problem& problem,
                                                   const NamedConditions& invariants,
                                                   const NamedConditions& assumptions) {
  return obligations_of(all_initialisation(domain, problem, invariants, assumptions, false, {}));
}

std::vector<ObligationResult> prove_initialisation(const model::Domain& domain, const model::Problem& problem,
                                                   const NamedConditions& invariants,
                                                   const NamedConditions& assumptions, const ProofOptions& options) {
  return all_initialisation(domain, problem, invariants, assumptions, true, options);
}

}  // namespace auvplan::verify
