#include "verify/lifted_encoder.hpp"

#include <set>

#include "model/error.hpp"

namespace auvplan::verify::detail {

namespace {

using model::Condition;
using model::Effect;

void collect_typed(const Condition& c, std::vector<model::TypedName>& out) {
  if (c.kind == Condition::Kind::Exists || c.kind == Condition::Kind::Forall)
    out.insert(out.end(), c.variables.begin(), c.variables.end());
  for (const auto& child : c.children) collect_typed(child, out);
}

void collect_typed(const Effect& e, std::vector<model::TypedName>& out) {
  if (e.kind == Effect::Kind::Forall) out.insert(out.end(), e.variables.begin(), e.variables.end());
  if (e.kind == Effect::Kind::When) collect_typed(e.condition, out);
  for (const auto& child : e.children) collect_typed(child, out);
}

void collect_changed(const Effect& e, std::set<std::string>& predicates, std::set<std::string>& functions) {
  if (e.kind == Effect::Kind::Add || e.kind == Effect::Kind::Delete) predicates.insert(e.atom.predicate);
  if (e.kind == Effect::Kind::Numeric) functions.insert(e.target.function);
  for (const auto& child : e.children) collect_changed(child, predicates, functions);
}

std::string bare(const std::string& variable) {
  return !variable.empty() && variable.front() == '?' ? variable.substr(1) : variable;
}

}  // namespace

LiftedEncoder::LiftedEncoder(z3::context& ctx, const model::Domain& domain,
                             const std::vector<model::Condition>& extra, const model::Problem* problem)
    : ctx_(ctx), domain_(domain), problem_(problem) {
  for (const auto& t : domain.types)
    if (t.name != "object") (void)group_of(t.name);  // rejects unknown parents early

  // One sort per top-level type unless some name is typed "object" or spans two top-level types.
  std::vector<model::TypedName> typed(domain.constants);
  for (const auto& p : domain.predicates) typed.insert(typed.end(), p.parameters.begin(), p.parameters.end());
  for (const auto& f : domain.functions) typed.insert(typed.end(), f.parameters.begin(), f.parameters.end());
  for (const auto& a : domain.actions) {
    typed.insert(typed.end(), a.parameters.begin(), a.parameters.end());
    collect_typed(a.precondition, typed);
    for (const auto& e : a.effects) collect_typed(e, typed);
  }
  for (const auto& c : extra) collect_typed(c, typed);
  if (problem) typed.insert(typed.end(), problem->objects.begin(), problem->objects.end());
  for (const auto& n : typed) {
    if (n.types.empty()) throw model::ModelError("'" + n.name + "' has no type");
    std::set<std::string> groups;
    for (const auto& t : n.types) groups.insert(group_of(t));
    if (groups.count("object") || groups.size() > 1) single_sort_ = true;
  }

  auto add_sort = [&](const std::string& name) {
    const z3::sort s = ctx_.uninterpreted_sort(name.c_str());
    sorts_.emplace(name, s);
    sort_list_.push_back(s);
  };
  if (single_sort_) {
    add_sort("object");
  } else {
    for (const auto& t : domain.types)
      if (t.name != "object" && group_of(t.name) == t.name && !sorts_.count(t.name)) add_sort(t.name);
  }
  for (const auto& t : domain.types) {
    if (t.name == "object" || sorts_.count(t.name)) continue;
    membership_.emplace(t.name, ctx_.function(("type." + t.name).c_str(), sort_of({t.name}), ctx_.bool_sort()));
  }

  std::set<std::string> changed_predicates, changed_functions;
  for (const auto& a : domain.actions)
    for (const auto& e : a.effects) collect_changed(e, changed_predicates, changed_functions);
  for (const auto& p : domain.predicates) {
    z3::sort_vector args(ctx_);
    for (const auto& x : p.parameters) args.push_back(sort_of(x.types));
    predicates_.emplace(p.name, ctx_.function(p.name.c_str(), args, ctx_.bool_sort()));
    if (changed_predicates.count(p.name)) dynamic_predicates_.push_back(p.name);
  }
  for (const auto& f : domain.functions) {
    z3::sort_vector args(ctx_);
    for (const auto& x : f.parameters) args.push_back(sort_of(x.types));
    functions_.emplace(f.name, ctx_.function(f.name.c_str(), args, ctx_.real_sort()));
    if (changed_functions.count(f.name)) dynamic_functions_.push_back(f.name);
  }

  auto add_object = [&](const model::TypedName& o) {
    if (objects_.count(o.name)) throw model::ModelError("object '" + o.name + "' is declared twice");
    objects_.emplace(o.name, ctx_.constant(o.name.c_str(), sort_of(o.types)));
    object_types_.emplace_back(o.name, o.types.front());
  };
  for (const auto& c : domain.constants) add_object(c);
  if (problem)
    for (const auto& o : problem->objects) add_object(o);
}

std::string LiftedEncoder::group_of(const std::string& type) const {
  std::string current = type;
  for (std::size_t steps = 0; steps <= domain_.types.size() + 1; ++steps) {
    if (current == "object") return "object";
    const model::TypeDecl* decl = domain_.find_type(current);
    if (decl == nullptr) throw model::ModelError("unknown type '" + current + "'");
    if (decl->parent == "object" || decl->parent.empty()) return current;
    current = decl->parent;
  }
  throw model::ModelError("cyclic type hierarchy at '" + type + "'");
}

z3::sort LiftedEncoder::sort_of(const std::vector<std::string>& types) const {
  if (single_sort_) return sorts_.at("object");
  return sorts_.at(group_of(types.front()));
}

z3::expr LiftedEncoder::member(const z3::expr& x, const std::vector<std::string>& types) const {
  z3::expr_vector options(ctx_);
  for (const auto& t : types) {
    if (t == "object" || sorts_.count(t)) return ctx_.bool_val(true);
    options.push_back(membership_.at(t)(x));
  }
  return z3::mk_or(options);
}

z3::expr_vector LiftedEncoder::axioms() const {
  z3::expr_vector out(ctx_);
  // Subtype implies parent type; siblings are disjoint (a PDDL object has exactly one declared type).
  for (const auto& [name, decl] : membership_) {
    const z3::expr x = ctx_.constant("var.x", decl.domain(0));
    const model::TypeDecl* t = domain_.find_type(name);
    if (membership_.count(t->parent)) out.push_back(z3::forall(x, z3::implies(decl(x), membership_.at(t->parent)(x))));
    for (const auto& [other, other_decl] : membership_) {
      if (other <= name || domain_.find_type(other)->parent != t->parent) continue;
      out.push_back(z3::forall(x, !(decl(x) && other_decl(x))));
    }
  }
  for (const z3::sort& s : sort_list_) {
    z3::expr_vector same(ctx_);
    for (const auto& [name, type] : object_types_)
      if (z3::eq(objects_.at(name).get_sort(), s)) same.push_back(objects_.at(name));
    if (same.size() > 1) out.push_back(z3::distinct(same));
  }
  for (const auto& [name, type] : object_types_) {
    const z3::expr o = objects_.at(name);
    for (const auto& [t, decl] : membership_) {
      if (!z3::eq(decl.domain(0), o.get_sort())) continue;
      const bool is = domain_.is_subtype(type, t);
      if (is) out.push_back(decl(o));
      else if (closed_world()) out.push_back(!decl(o));
    }
  }
  return out;
}

z3::func_decl LiftedEncoder::predicate(const std::string& name) const {
  const auto it = predicates_.find(name);
  if (it == predicates_.end()) throw model::ModelError("unknown predicate '" + name + "'");
  return it->second;
}

z3::func_decl LiftedEncoder::function(const std::string& name) const {
  const auto it = functions_.find(name);
  if (it == functions_.end()) throw model::ModelError("unknown function '" + name + "'");
  return it->second;
}

bool LiftedEncoder::is_static_predicate(const std::string& name) const {
  return std::find(dynamic_predicates_.begin(), dynamic_predicates_.end(), name) == dynamic_predicates_.end();
}

bool LiftedEncoder::is_static_function(const std::string& name) const {
  return std::find(dynamic_functions_.begin(), dynamic_functions_.end(), name) == dynamic_functions_.end();
}

Bindings LiftedEncoder::parameters(const model::Action& action) const {
  Bindings b;
  for (const auto& p : action.parameters)
    b.emplace(p.name, ctx_.constant(("arg." + bare(p.name)).c_str(), sort_of(p.types)));
  return b;
}

z3::expr LiftedEncoder::term(const model::Term& t, const Bindings& b) const {
  if (t.is_variable()) {
    const auto it = b.find(t.name);
    if (it == b.end()) throw model::ModelError("unbound variable '" + t.name + "'");
    return it->second;
  }
  const auto it = objects_.find(t.name);
  if (it == objects_.end()) throw model::ModelError("unknown object '" + t.name + "'");
  return it->second;
}

z3::expr LiftedEncoder::number(const model::Number& n) const {
  const std::string den = n.denominator();
  const std::string text = den == "1" ? n.numerator() : n.numerator() + "/" + den;
  return ctx_.real_val(text.c_str());
}

namespace {
z3::expr_vector arguments(const LiftedEncoder& e, const std::vector<model::Term>& terms, const Bindings& b,
                          const std::vector<model::TypedName>& parameters, const std::string& what) {
  if (terms.size() != parameters.size())
    throw model::ModelError("'" + what + "' takes " + std::to_string(parameters.size()) + " arguments, got " +
                            std::to_string(terms.size()));
  z3::expr_vector out(e.ctx());
  for (const auto& t : terms) out.push_back(e.term(t, b));
  for (unsigned i = 0; i < out.size(); ++i)
    if (!z3::eq(out[static_cast<int>(i)].get_sort(), e.sort_of(parameters[i].types)))
      throw model::ModelError("argument " + std::to_string(i + 1) + " of '" + what + "' has the wrong type");
  return out;
}
}  // namespace

z3::expr LiftedEncoder::condition(const model::Condition& c, const StateView& s, const Bindings& b) const {
  using K = model::Condition::Kind;
  switch (c.kind) {
    case K::True: return ctx_.bool_val(true);
    case K::Atom: {
      const model::PredicateDecl* d = domain_.find_predicate(c.atom.predicate);
      if (d == nullptr) throw model::ModelError("unknown predicate '" + c.atom.predicate + "'");
      return s.atom(d->name, arguments(*this, c.atom.arguments, b, d->parameters, d->name));
    }
    case K::TermEqual: {
      const z3::expr l = term(c.left, b), r = term(c.right, b);
      if (!z3::eq(l.get_sort(), r.get_sort())) return ctx_.bool_val(false);
      return l == r;
    }
    case K::Compare: {
      const z3::expr l = expression(c.lhs, s, b), r = expression(c.rhs, s, b);
      switch (c.comparison) {
        case model::Comparison::Less: return l < r;
        case model::Comparison::LessEqual: return l <= r;
        case model::Comparison::Equal: return l == r;
        case model::Comparison::GreaterEqual: return l >= r;
        case model::Comparison::Greater: return l > r;
      }
      break;
    }
    case K::And:
    case K::Or: {
      z3::expr_vector parts(ctx_);
      for (const auto& child : c.children) parts.push_back(condition(child, s, b));
      return c.kind == K::And ? z3::mk_and(parts) : z3::mk_or(parts);
    }
    case K::Not: return !condition(c.children.at(0), s, b);
    case K::Imply: return z3::implies(condition(c.children.at(0), s, b), condition(c.children.at(1), s, b));
    case K::Exists:
    case K::Forall: return quantifier(c, s, b);
  }
  throw model::ModelError("malformed condition");
}

z3::expr LiftedEncoder::quantifier(const model::Condition& c, const StateView& s, const Bindings& b) const {
  const bool exists = c.kind == model::Condition::Kind::Exists;
  if (closed_world()) {
    // Expand over the objects of the variables' types, one variable at a time.
    std::vector<Bindings> bindings{b};
    for (const auto& v : c.variables) {
      std::vector<Bindings> next;
      for (const auto& partial : bindings)
        for (const auto& [name, type] : object_types_) {
          bool fits = false;
          for (const auto& t : v.types) fits = fits || domain_.is_subtype(type, t);
          if (!fits) continue;
          Bindings extended = partial;
          extended.insert_or_assign(v.name, objects_.at(name));
          next.push_back(std::move(extended));
        }
      bindings = std::move(next);
    }
    z3::expr_vector parts(ctx_);
    for (const auto& x : bindings) parts.push_back(condition(c.children.at(0), s, x));
    return exists ? z3::mk_or(parts) : z3::mk_and(parts);
  }
  Bindings inner = b;
  z3::expr_vector vars(ctx_), guards(ctx_);
  for (const auto& v : c.variables) {
    const z3::expr x = ctx_.constant(("var." + bare(v.name)).c_str(), sort_of(v.types));
    vars.push_back(x);
    const z3::expr g = member(x, v.types);
    if (!g.is_true()) guards.push_back(g);
    inner.insert_or_assign(v.name, x);
  }
  const z3::expr body = condition(c.children.at(0), s, inner);
  if (guards.empty()) return exists ? z3::exists(vars, body) : z3::forall(vars, body);
  const z3::expr guard = z3::mk_and(guards);
  return exists ? z3::exists(vars, guard && body) : z3::forall(vars, z3::implies(guard, body));
}

z3::expr LiftedEncoder::expression(const model::Expression& e, const StateView& s, const Bindings& b) const {
  using K = model::Expression::Kind;
  switch (e.kind) {
    case K::Constant: return number(e.constant);
    case K::Fluent: {
      const model::FunctionDecl* d = domain_.find_function(e.fluent.function);
      if (d == nullptr) throw model::ModelError("unknown function '" + e.fluent.function + "'");
      return s.fluent(d->name, arguments(*this, e.fluent.arguments, b, d->parameters, d->name));
    }
    case K::Arithmetic: {
      if (e.operands.empty()) throw model::ModelError("arithmetic without operands");
      std::vector<z3::expr> xs;
      for (const auto& o : e.operands) xs.push_back(expression(o, s, b));
      z3::expr r = xs.front();
      switch (e.op) {
        case model::ArithmeticOp::Negate: return -r;
        case model::ArithmeticOp::Add:
          for (std::size_t i = 1; i < xs.size(); ++i) r = r + xs[i];
          return r;
        case model::ArithmeticOp::Multiply:
          for (std::size_t i = 1; i < xs.size(); ++i) r = r * xs[i];
          return r;
        case model::ArithmeticOp::Subtract:
          if (xs.size() == 1) return -r;
          return r - xs.at(1);
        case model::ArithmeticOp::Divide:
          if (divisors_) divisors_->push_back(xs.at(1));
          return r / xs.at(1);
      }
      break;
    }
  }
  throw model::ModelError("malformed expression");
}

z3::expr SymbolicState::atom(const std::string& p, const z3::expr_vector& args) const {
  return e_.predicate(p)(args);
}

z3::expr SymbolicState::fluent(const std::string& f, const z3::expr_vector& args) const {
  return e_.function(f)(args);
}

namespace {
z3::expr same_arguments(z3::context& ctx, const z3::expr_vector& a, const z3::expr_vector& b) {
  z3::expr_vector eqs(ctx);
  for (unsigned i = 0; i < a.size(); ++i) eqs.push_back(a[static_cast<int>(i)] == b[static_cast<int>(i)]);
  return z3::mk_and(eqs);
}

model::Term object_term(const std::string& name) { return model::Term{name}; }
}  // namespace

z3::expr InitialState::atom(const std::string& p, const z3::expr_vector& args) const {
  z3::context& ctx = e_.ctx();
  z3::expr_vector options(ctx);
  for (const auto& a : p_.initial_atoms) {
    if (a.predicate != p) continue;
    if (a.arguments.size() != args.size()) throw model::ModelError("initial atom of '" + p + "' has wrong arity");
    z3::expr_vector values(ctx);
    for (const auto& t : a.arguments) values.push_back(e_.term(object_term(t.name), {}));
    options.push_back(same_arguments(ctx, values, args));
  }
  return z3::mk_or(options).simplify();
}

z3::expr InitialState::fluent(const std::string& f, const z3::expr_vector& args) const {
  z3::context& ctx = e_.ctx();
  const z3::func_decl d = e_.function(f);
  z3::sort_vector sorts(ctx);
  for (unsigned i = 0; i < d.arity(); ++i) sorts.push_back(d.domain(i));
  z3::expr value = ctx.function(("undefined." + f).c_str(), sorts, ctx.real_sort())(args);
  // Later values override earlier ones, so iterate backwards and nest ites outward.
  for (auto it = p_.initial_values.rbegin(); it != p_.initial_values.rend(); ++it) {
    if (it->fluent.function != f) continue;
    z3::expr_vector values(ctx);
    for (const auto& t : it->fluent.arguments) values.push_back(e_.term(object_term(t.name), {}));
    if (values.size() != args.size()) throw model::ModelError("initial value of '" + f + "' has wrong arity");
    value = z3::ite(same_arguments(ctx, values, args), e_.number(it->value), value);
  }
  return value.simplify();
}

SuccessorState::SuccessorState(const LiftedEncoder& e, const StateView& before, const model::Action& action,
                               const Bindings& bindings)
    : e_(e), before_(before) {
  collect(action.effects, e.ctx().bool_val(true), bindings, z3::expr_vector(e.ctx()), e.ctx().bool_val(true));
}

void SuccessorState::collect(const std::vector<model::Effect>& effects, const z3::expr& cond, const Bindings& b,
                             const z3::expr_vector& vars, const z3::expr& guard) {
  using K = model::Effect::Kind;
  for (const auto& eff : effects) {
    switch (eff.kind) {
      case K::Add:
      case K::Delete: {
        const model::PredicateDecl* d = e_.domain().find_predicate(eff.atom.predicate);
        if (d == nullptr) throw model::ModelError("unknown predicate '" + eff.atom.predicate + "'");
        Change c{cond, arguments(e_, eff.atom.arguments, b, d->parameters, d->name), vars, guard,
                 model::NumericOp::Assign, std::nullopt};
        (eff.kind == K::Add ? adds_ : dels_)[d->name].push_back(std::move(c));
        break;
      }
      case K::Numeric: {
        if (!vars.empty())
          throw model::ModelError("a numeric effect inside a forall effect is not supported by the SMT encoding");
        const model::FunctionDecl* d = e_.domain().find_function(eff.target.function);
        if (d == nullptr) throw model::ModelError("unknown function '" + eff.target.function + "'");
        Change c{cond, arguments(e_, eff.target.arguments, b, d->parameters, d->name), vars, guard, eff.op,
                 e_.expression(eff.value, before_, b)};
        numeric_[d->name].push_back(std::move(c));
        break;
      }
      case K::When: collect(eff.children, cond && e_.condition(eff.condition, before_, b), b, vars, guard); break;
      case K::Forall: {
        Bindings inner = b;
        z3::expr_vector more = vars;
        z3::expr g = guard;
        for (const auto& v : eff.variables) {
          const z3::expr x = e_.ctx().constant(("var." + bare(v.name)).c_str(), e_.sort_of(v.types));
          more.push_back(x);
          if (const z3::expr m = e_.member(x, v.types); !m.is_true()) g = g && m;
          inner.insert_or_assign(v.name, x);
        }
        collect(eff.children, cond, inner, more, g);
        break;
      }
    }
  }
}

z3::expr SuccessorState::match(const Change& c, const z3::expr_vector& args) const {
  z3::context& ctx = e_.ctx();
  z3::expr body = c.condition && same_arguments(ctx, c.arguments, args);
  if (c.variables.empty()) return body.simplify();
  // A forall variable that is itself an argument is determined by the queried atom: substitute it.
  z3::expr_vector src(ctx), dst(ctx), remaining(ctx);
  for (const z3::expr& v : c.variables) {
    bool found = false;
    for (unsigned i = 0; i < c.arguments.size() && !found; ++i)
      if (z3::eq(c.arguments[static_cast<int>(i)], v)) {
        src.push_back(v);
        dst.push_back(args[static_cast<int>(i)]);
        found = true;
      }
    if (!found) remaining.push_back(v);
  }
  z3::expr r = (c.guard && body).substitute(src, dst);
  if (!remaining.empty()) r = z3::exists(remaining, r);
  return r.simplify();
}

z3::expr SuccessorState::atom(const std::string& p, const z3::expr_vector& args) const {
  z3::context& ctx = e_.ctx();
  const z3::expr before = before_.atom(p, args);
  z3::expr_vector added(ctx), deleted(ctx);
  if (const auto it = adds_.find(p); it != adds_.end())
    for (const auto& c : it->second) added.push_back(match(c, args));
  if (const auto it = dels_.find(p); it != dels_.end())
    for (const auto& c : it->second) deleted.push_back(match(c, args));
  if (added.empty() && deleted.empty()) return before;
  return (z3::mk_or(added) || (!z3::mk_or(deleted) && before)).simplify();
}

z3::expr SuccessorState::fluent(const std::string& f, const z3::expr_vector& args) const {
  z3::expr v = before_.fluent(f, args);
  const auto it = numeric_.find(f);
  if (it == numeric_.end()) return v;
  for (const auto& c : it->second) {
    const z3::expr m = match(c, args);
    const z3::expr& x = *c.value;
    switch (c.op) {
      case model::NumericOp::Assign: v = z3::ite(m, x, v); break;
      case model::NumericOp::Increase: v = z3::ite(m, v + x, v); break;
      case model::NumericOp::Decrease: v = z3::ite(m, v - x, v); break;
      case model::NumericOp::ScaleUp: v = z3::ite(m, v * x, v); break;
      case model::NumericOp::ScaleDown: v = z3::ite(m, v / x, v); break;
    }
  }
  return v.simplify();
}

std::string value_text(const z3::expr& v) {
  if (v.is_bool()) {
    if (v.is_true()) return "true";
    if (v.is_false()) return "false";
  }
  if (v.is_numeral()) return Z3_get_numeral_string(v.ctx(), v);
  std::string s = v.to_string();
  // Z3 names model elements "waypoint!val!0": print them as PDDL-friendly object names "waypoint_0".
  if (const auto at = s.find("!val!"); at != std::string::npos) s.replace(at, 5, "_");
  return s;
}

}  // namespace auvplan::verify::detail
