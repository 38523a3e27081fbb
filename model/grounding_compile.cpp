// Grounder, part 1: symbols, static predicates and functions, and the compilation of the lifted conditions and
// effects into resolved negation normal form (model/grounding_internal.hpp).
#include <algorithm>

#include "model/error.hpp"
#include "model/grounding_internal.hpp"

namespace auvplan::model::grounding_detail {

namespace {

void collect_updated(const Effect& e, std::unordered_set<std::string>& predicates,
                     std::unordered_set<std::string>& functions, std::unordered_set<std::string>& added) {
  switch (e.kind) {
    case Effect::Kind::Add:
      added.insert(e.atom.predicate);
      predicates.insert(e.atom.predicate);
      break;
    case Effect::Kind::Delete:
      predicates.insert(e.atom.predicate);
      break;
    case Effect::Kind::Numeric:
      functions.insert(e.target.function);
      break;
    case Effect::Kind::When:
    case Effect::Kind::Forall:
      for (const auto& child : e.children) collect_updated(child, predicates, functions, added);
      break;
  }
}

bool reads_total_time(const Expression& e) {
  if (e.kind == Expression::Kind::Fluent) return e.fluent.function == "total-time" && e.fluent.arguments.empty();
  return std::any_of(e.operands.begin(), e.operands.end(), reads_total_time);
}

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : " ") + i;
  return s;
}

// Resolves names while compiling one action (or the goal): the scope maps variables to slots.
class Compiler {
 public:
  Compiler(const Symbols& symbols, std::string context) : symbols_(symbols), context_(std::move(context)) {}

  int declare(const TypedName& variable) {
    scope_.emplace_back(variable.name, slots_);
    return slots_++;
  }
  void pop(std::size_t count) { scope_.resize(scope_.size() - count); }
  int slots() const { return slots_; }

  LTerm term(const Term& t) const {
    LTerm out;
    if (t.is_variable()) {
      for (auto it = scope_.rbegin(); it != scope_.rend(); ++it)
        if (it->first == t.name) {
          out.slot = it->second;
          return out;
        }
      fail("undeclared variable " + t.name);
    }
    const auto it = symbols_.object_ids.find(t.name);
    if (it == symbols_.object_ids.end()) fail("unknown object or constant '" + t.name + "'");
    out.object = it->second;
    return out;
  }

  std::vector<LTerm> terms(const std::vector<Term>& ts) const {
    std::vector<LTerm> out;
    out.reserve(ts.size());
    for (const auto& t : ts) out.push_back(term(t));
    return out;
  }

  int predicate(const Atom& atom) const {
    const auto it = symbols_.predicate_ids.find(atom.predicate);
    if (it == symbols_.predicate_ids.end()) fail("undeclared predicate '" + atom.predicate + "'");
    const std::size_t arity = symbols_.predicate_arity[static_cast<std::size_t>(it->second)];
    if (arity != atom.arguments.size())
      fail("predicate '" + atom.predicate + "' takes " + std::to_string(arity) + " arguments, given " +
           std::to_string(atom.arguments.size()));
    return it->second;
  }

  int function(const FluentTerm& f) const {
    const auto it = symbols_.function_ids.find(f.function);
    if (it == symbols_.function_ids.end()) fail("undeclared function '" + f.function + "'");
    const std::size_t arity = symbols_.function_arity[static_cast<std::size_t>(it->second)];
    if (arity != f.arguments.size())
      fail("function '" + f.function + "' takes " + std::to_string(arity) + " arguments, given " +
           std::to_string(f.arguments.size()));
    return it->second;
  }

  LExpr expression(const Expression& e) const {
    LExpr out;
    out.kind = static_cast<GroundExpression::Kind>(e.kind);
    switch (e.kind) {
      case Expression::Kind::Constant:
        out.constant = e.constant;
        break;
      case Expression::Kind::Fluent:
        out.kind = GroundExpression::Kind::Variable;
        out.function = function(e.fluent);
        out.arguments = terms(e.fluent.arguments);
        break;
      case Expression::Kind::Arithmetic: {
        out.kind = GroundExpression::Kind::Arithmetic;
        out.op = e.op;
        const std::size_t n = e.operands.size();
        if (e.op == ArithmeticOp::Subtract && n == 1) out.op = ArithmeticOp::Negate;
        const bool ok = out.op == ArithmeticOp::Negate                                         ? n == 1
                        : (out.op == ArithmeticOp::Subtract || out.op == ArithmeticOp::Divide) ? n == 2
                                                                                               : n >= 1;
        if (!ok) fail("arithmetic operator with " + std::to_string(n) + " operands");
        for (const auto& operand : e.operands) out.operands.push_back(expression(operand));
        if (out.operands.size() == 1 && out.op != ArithmeticOp::Negate) return out.operands.front();
        break;
      }
    }
    return out;
  }

  // Negation normal form: `positive` false compiles the negation of `c`.
  LCond condition(const Condition& c, bool positive) {
    LCond out;
    using K = Condition::Kind;
    switch (c.kind) {
      case K::True:
        out.kind = positive ? LCond::Kind::True : LCond::Kind::False;
        return out;
      case K::Atom:
        out.kind = positive ? LCond::Kind::Atom : LCond::Kind::NotAtom;
        out.predicate = predicate(c.atom);
        out.arguments = terms(c.atom.arguments);
        return out;
      case K::TermEqual:
        out.kind = positive ? LCond::Kind::Equal : LCond::Kind::NotEqual;
        out.arguments = {term(c.left), term(c.right)};
        return out;
      case K::Compare:
        return compare(c, positive);
      case K::And:
      case K::Or: {
        const bool conjunction = (c.kind == K::And) == positive;
        out.kind = conjunction ? LCond::Kind::And : LCond::Kind::Or;
        for (const auto& child : c.children) add_child(out, condition(child, positive));
        return out;
      }
      case K::Not:
        if (c.children.size() != 1) fail("'not' with " + std::to_string(c.children.size()) + " operands");
        return condition(c.children.front(), !positive);
      case K::Imply:
        if (c.children.size() != 2) fail("'imply' with " + std::to_string(c.children.size()) + " operands");
        // a -> b  ==  (or (not a) b);  not (a -> b)  ==  (and a (not b)).
        out.kind = positive ? LCond::Kind::Or : LCond::Kind::And;
        add_child(out, condition(c.children[0], !positive));
        add_child(out, condition(c.children[1], positive));
        return out;
      case K::Exists:
      case K::Forall: {
        if (c.children.size() != 1) fail("quantifier without a body");
        const bool universal = (c.kind == K::Forall) == positive;
        out.kind = universal ? LCond::Kind::Forall : LCond::Kind::Exists;
        for (const auto& v : c.variables) {
          out.slots.push_back(declare(v));
          out.domains.push_back(symbols_.objects_of(v.types));
        }
        out.children.push_back(condition(c.children.front(), positive));
        pop(c.variables.size());
        return out;
      }
    }
    fail("unknown condition kind");
  }

  LEffect effect(const Effect& e) {
    LEffect out;
    out.kind = e.kind;
    switch (e.kind) {
      case Effect::Kind::Add:
      case Effect::Kind::Delete:
        out.predicate = predicate(e.atom);
        out.arguments = terms(e.atom.arguments);
        break;
      case Effect::Kind::Numeric:
        out.op = e.op;
        out.function = function(e.target);
        out.arguments = terms(e.target.arguments);
        out.value = expression(e.value);
        break;
      case Effect::Kind::When:
        out.condition = condition(e.condition, true);
        for (const auto& child : e.children) out.children.push_back(effect(child));
        break;
      case Effect::Kind::Forall:
        for (const auto& v : e.variables) {
          out.slots.push_back(declare(v));
          out.domains.push_back(symbols_.objects_of(v.types));
        }
        for (const auto& child : e.children) out.children.push_back(effect(child));
        pop(e.variables.size());
        break;
    }
    return out;
  }

  [[noreturn]] void fail(const std::string& message) const { throw ModelError(context_ + ": " + message); }

 private:
  LCond compare(const Condition& c, bool positive) const {
    LCond out;
    out.kind = LCond::Kind::Compare;
    out.lhs = expression(c.lhs);
    out.rhs = expression(c.rhs);
    out.comparison = c.comparison;
    if (positive) return out;
    switch (c.comparison) {
      case Comparison::Less:
        out.comparison = Comparison::GreaterEqual;
        return out;
      case Comparison::LessEqual:
        out.comparison = Comparison::Greater;
        return out;
      case Comparison::GreaterEqual:
        out.comparison = Comparison::Less;
        return out;
      case Comparison::Greater:
        out.comparison = Comparison::LessEqual;
        return out;
      case Comparison::Equal:
        break;
    }
    // (not (= a b))  ==  (or (< a b) (> a b)).
    LCond less = out, greater = out;
    less.comparison = Comparison::Less;
    greater.comparison = Comparison::Greater;
    LCond either;
    either.kind = LCond::Kind::Or;
    either.children = {std::move(less), std::move(greater)};
    return either;
  }

  // Flattens nested and/and and or/or.
  static void add_child(LCond& parent, LCond child) {
    if (child.kind == parent.kind) {
      for (auto& grandchild : child.children) parent.children.push_back(std::move(grandchild));
    } else {
      parent.children.push_back(std::move(child));
    }
  }

  const Symbols& symbols_;
  std::string context_;
  std::vector<std::pair<std::string, int>> scope_;
  int slots_ = 0;
};

}  // namespace

int KeyTable::find(const Key& key) const {
  const auto it = ids_.find(key);
  return it == ids_.end() ? -1 : it->second;
}

int KeyTable::intern_named(const Key& key, std::string name) {
  const auto [it, inserted] = ids_.try_emplace(key, static_cast<int>(names_.size()));
  if (inserted) names_.push_back(std::move(name));
  return it->second;
}

int KeyTable::intern(const Key& key, const std::vector<std::string>& symbols, const std::vector<std::string>& objects) {
  const auto [it, inserted] = ids_.try_emplace(key, static_cast<int>(names_.size()));
  if (inserted) {
    std::string name = "(" + symbols[static_cast<std::size_t>(key[0])];
    for (std::size_t i = 1; i < key.size(); ++i) name += " " + objects[static_cast<std::size_t>(key[i])];
    names_.push_back(name + ")");
  }
  return it->second;
}

const std::vector<int>& Symbols::objects_of(const std::vector<std::string>& types) const {
  const std::string key = types.empty() ? std::string("object") : join(types);
  const auto cached = domain_cache.find(key);
  if (cached != domain_cache.end()) return cached->second;
  std::vector<int> members;
  for (std::size_t o = 0; o < objects.size(); ++o) {
    const bool member = std::any_of(object_types[o].begin(), object_types[o].end(), [&](const std::string& t) {
      return types.empty() || std::any_of(types.begin(), types.end(),
                                          [&](const std::string& wanted) { return domain->is_subtype(t, wanted); });
    });
    if (member) members.push_back(static_cast<int>(o));
  }
  return domain_cache.emplace(key, std::move(members)).first->second;
}

Symbols make_symbols(const Domain& domain, const Problem& problem) {
  Symbols s;
  s.domain = &domain;
  auto add_object = [&](const TypedName& o) {
    const auto [it, inserted] = s.object_ids.try_emplace(o.name, static_cast<int>(s.objects.size()));
    if (inserted) {
      s.objects.push_back(o.name);
      s.object_types.push_back(o.types.empty() ? std::vector<std::string>{"object"} : o.types);
    } else {  // declared both as a constant and as an object: it belongs to all the types named
      auto& types = s.object_types[static_cast<std::size_t>(it->second)];
      for (const auto& t : o.types)
        if (std::find(types.begin(), types.end(), t) == types.end()) types.push_back(t);
    }
  };
  for (const auto& c : domain.constants) add_object(c);
  for (const auto& o : problem.objects) add_object(o);

  std::unordered_set<std::string> updated_predicates, updated_functions, added_predicates;
  for (const auto& a : domain.actions)
    for (const auto& e : a.effects) collect_updated(e, updated_predicates, updated_functions, added_predicates);
  for (const auto& p : domain.predicates) {
    if (!s.predicate_ids.try_emplace(p.name, static_cast<int>(s.predicates.size())).second)
      throw ModelError("predicate '" + p.name + "' declared twice");
    s.predicates.push_back(p.name);
    s.predicate_arity.push_back(p.parameters.size());
    s.predicate_static.push_back(updated_predicates.count(p.name) == 0);
    s.predicate_added.push_back(added_predicates.count(p.name) > 0);
  }
  for (const auto& f : domain.functions) {
    if (!s.function_ids.try_emplace(f.name, static_cast<int>(s.functions.size())).second)
      throw ModelError("function '" + f.name + "' declared twice");
    s.functions.push_back(f.name);
    s.function_arity.push_back(f.parameters.size());
    s.function_static.push_back(updated_functions.count(f.name) == 0);
  }
  if (problem.metric && s.function_ids.count("total-time") == 0 && reads_total_time(problem.metric->expression)) {
    s.total_time = static_cast<int>(s.functions.size());
    s.function_ids.emplace("total-time", s.total_time);
    s.functions.emplace_back("total-time");
    s.function_arity.push_back(0);
    s.function_static.push_back(false);
  }
  return s;
}

LAction compile_action(const Action& action, const Symbols& symbols) {
  Compiler compiler(symbols, "action '" + action.name + "'");
  LAction out;
  out.name = action.name;
  for (const auto& p : action.parameters) {
    compiler.declare(p);
    out.parameter_domains.push_back(symbols.objects_of(p.types));
  }
  out.precondition = compiler.condition(action.precondition, true);
  for (const auto& e : action.effects) out.effects.push_back(compiler.effect(e));
  out.slots = compiler.slots();
  return out;
}

LCond compile_goal(const Condition& goal, const Symbols& symbols, int& slots) {
  Compiler compiler(symbols, "goal");
  LCond out = compiler.condition(goal, true);
  slots = compiler.slots();
  return out;
}

LExpr compile_metric(const Expression& expression, const Symbols& symbols) {
  return Compiler(symbols, "metric").expression(expression);
}

InitialState read_initial_state(const Problem& problem, const Symbols& symbols, KeyTable& propositions,
                                KeyTable& variables) {
  InitialState init;
  auto objects_key = [&](int symbol, const std::vector<Term>& args, const std::string& what) {
    Key key{symbol};
    for (const auto& a : args) {
      const auto it = symbols.object_ids.find(a.name);
      if (it == symbols.object_ids.end())
        throw ModelError("initial state: " + what + ": unknown object '" + a.name + "'");
      key.push_back(it->second);
    }
    return key;
  };
  for (const auto& atom : problem.initial_atoms) {
    const auto it = symbols.predicate_ids.find(atom.predicate);
    if (it == symbols.predicate_ids.end())
      throw ModelError("initial state: undeclared predicate '" + atom.predicate + "'");
    if (symbols.predicate_arity[static_cast<std::size_t>(it->second)] != atom.arguments.size())
      throw ModelError("initial state: wrong number of arguments for predicate '" + atom.predicate + "'");
    const Key key = objects_key(it->second, atom.arguments, "predicate '" + atom.predicate + "'");
    if (symbols.predicate_static[static_cast<std::size_t>(it->second)]) {
      init.static_atoms.insert(key);
    } else {
      // The initial state is read first, so an atom new to the table is new to the initial state.
      const std::size_t before = propositions.size();
      const int id = propositions.intern(key, symbols.predicates, symbols.objects);
      if (propositions.size() > before) init.true_propositions.push_back(id);
      if (!symbols.predicate_added[static_cast<std::size_t>(it->second)]) init.never_added_atoms.insert(key);
    }
  }
  for (const auto& value : problem.initial_values) {
    const auto& f = value.fluent;
    const auto it = symbols.function_ids.find(f.function);
    if (it == symbols.function_ids.end()) throw ModelError("initial state: undeclared function '" + f.function + "'");
    if (symbols.function_arity[static_cast<std::size_t>(it->second)] != f.arguments.size())
      throw ModelError("initial state: wrong number of arguments for function '" + f.function + "'");
    const Key key = objects_key(it->second, f.arguments, "function '" + f.function + "'");
    auto check_same = [&](const Number& previous) {
      if (!(previous == value.value))
        throw ModelError("initial state: function '" + f.function + "' is given two different values (" +
                         previous.canonical() + " and " + value.value.canonical() + ")");
    };
    if (symbols.function_static[static_cast<std::size_t>(it->second)]) {
      const auto [slot, inserted] = init.static_values.try_emplace(key, value.value);
      if (!inserted) check_same(slot->second);
    } else {
      const int id = variables.intern(key, symbols.functions, symbols.objects);
      const auto [slot, inserted] = init.variable_values.try_emplace(id, value.value);
      if (!inserted) check_same(slot->second);
    }
  }
  return init;
}

}  // namespace auvplan::model::grounding_detail
