#pragma once
// Internals of the grounder (model/grounding.hpp), shared by its .cpp files only; not for other modules.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "model/domain.hpp"
#include "model/ground_task.hpp"
#include "model/grounding.hpp"
#include "model/problem.hpp"

namespace auvplan::model::grounding_detail {

// A ground atom or fluent term as {symbol id, object ids...}.
using Key = std::vector<int>;
struct KeyHash {
  std::size_t operator()(const Key& k) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (const int v : k) h = (h ^ static_cast<std::size_t>(static_cast<unsigned>(v))) * 1099511628211ull;
    return h;
  }
};

// Interns keys to dense ids and keeps their PDDL names ("(at rover0 wp1)").
class KeyTable {
 public:
  int find(const Key& key) const;  // -1 when absent
  int intern(const Key& key, const std::vector<std::string>& symbols, const std::vector<std::string>& objects);
  // A key that names no predicate or function (the grounder's own goal propositions), with its name.
  int intern_named(const Key& key, std::string name);
  std::size_t size() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::unordered_map<Key, int, KeyHash> ids_;
  std::vector<std::string> names_;
};

// Objects, predicates and functions by dense id; which ones are static.
struct Symbols {
  std::vector<std::string> objects;
  std::vector<std::vector<std::string>> object_types;
  std::unordered_map<std::string, int> object_ids;
  std::vector<std::string> predicates;
  std::vector<std::size_t> predicate_arity;
  std::vector<bool> predicate_static;
  std::vector<bool> predicate_added;  // some action adds it (a changing predicate that is only deleted is not)
  std::unordered_map<std::string, int> predicate_ids;
  std::vector<std::string> functions;
  std::vector<std::size_t> function_arity;
  std::vector<bool> function_static;
  std::unordered_map<std::string, int> function_ids;
  // The function id of `total-time` when the metric reads it and the domain does not declare it (the last function,
  // nullary, changing): the plan length, one unit per step (docs/pddl.md); -1 otherwise.
  int total_time = -1;
  // The objects of a parameter's type list (union for `either`), cached by the list.
  mutable std::unordered_map<std::string, std::vector<int>> domain_cache;
  const Domain* domain = nullptr;

  const std::vector<int>& objects_of(const std::vector<std::string>& types) const;
};

Symbols make_symbols(const Domain& domain, const Problem& problem);

// A term resolved to an environment slot (parameter or quantified variable) or to an object.
struct LTerm {
  int slot = -1;
  int object = -1;
};

struct LExpr {
  GroundExpression::Kind kind = GroundExpression::Kind::Constant;
  Number constant;
  int function = -1;
  std::vector<LTerm> arguments;
  ArithmeticOp op = ArithmeticOp::Add;
  std::vector<LExpr> operands;
};

// A condition in negation normal form.
struct LCond {
  enum class Kind { True, False, Atom, NotAtom, Equal, NotEqual, Compare, And, Or, Forall, Exists };
  Kind kind = Kind::True;
  int predicate = -1;            // Atom / NotAtom
  std::vector<LTerm> arguments;  // Atom / NotAtom; Equal / NotEqual use the first two
  Comparison comparison = Comparison::Equal;
  LExpr lhs, rhs;                         // Compare
  std::vector<int> slots;                 // Forall / Exists: the quantified variables' slots
  std::vector<std::vector<int>> domains;  // and their objects
  std::vector<LCond> children;
};

struct LEffect {
  Effect::Kind kind = Effect::Kind::Add;
  int predicate = -1;
  std::vector<LTerm> arguments;  // Add / Delete, or the numeric target's arguments
  NumericOp op = NumericOp::Assign;
  int function = -1;  // Numeric target
  LExpr value;
  LCond condition;  // When
  std::vector<int> slots;
  std::vector<std::vector<int>> domains;  // Forall
  std::vector<LEffect> children;
};

struct LAction {
  std::string name;
  std::vector<std::vector<int>> parameter_domains;
  int slots = 0;  // parameters first, then every quantified variable
  LCond precondition;
  std::vector<LEffect> effects;
};

// Compilation of the lifted parts into the resolved, NNF form. `context` names the place for errors.
LAction compile_action(const Action& action, const Symbols& symbols);
LCond compile_goal(const Condition& goal, const Symbols& symbols, int& slots);
LExpr compile_metric(const Expression& expression, const Symbols& symbols);

// The initial state, split into its static and its changing parts.
struct InitialState {
  std::unordered_set<Key, KeyHash> static_atoms;
  // Initial atoms of changing predicates no action adds: such an atom can only ever hold if it holds initially.
  std::unordered_set<Key, KeyHash> never_added_atoms;
  std::unordered_map<Key, Number, KeyHash> static_values;
  std::vector<int> true_propositions;               // ids in the proposition table
  std::unordered_map<int, Number> variable_values;  // by id in the variable table
};

// The growing ground task: temporary ids, before reachability pruning and renumbering.
struct Workspace {
  const Symbols& symbols;
  const GroundingOptions& options;
  InitialState init;
  KeyTable propositions;
  KeyTable variables;
  std::vector<GroundAction> actions;
  std::size_t actions_before_pruning = 0;
};

InitialState read_initial_state(const Problem& problem, const Symbols& symbols, KeyTable& propositions,
                                KeyTable& variables);

// Disjunctive normal form of a ground condition; an empty list is "false".
using Dnf = std::vector<GroundConjunction>;

// Ground one condition under `env`; throws InputError("<describe()>: ...") beyond `limit` alternatives.
Dnf ground_condition(const LCond& condition, std::vector<int>& env, Workspace& ws, std::size_t limit,
                     const std::function<std::string()>& describe);

// The goal split at its top-level conjunctions (and, forall): the parts with one alternative are conjoined, the parts
// with several (each simplified, at most `limit`) are returned as disjunctions. `possible` is false when some part is
// statically false.
struct GoalClauses {
  bool possible = true;
  GroundConjunction conjunction;
  std::vector<Dnf> disjunctions;
};
GoalClauses ground_goal(const LCond& goal, std::vector<int>& env, Workspace& ws, std::size_t limit);

// Instantiates every schema into ws.actions (static pruning, splitting).
void instantiate_actions(const std::vector<LAction>& actions, Workspace& ws);

// False when the expression reads an undefined static fluent.
bool ground_expression(const LExpr& expression, const std::vector<int>& env, Workspace& ws, GroundExpression& out);

// Relaxed reachability: which actions, conditional effects and propositions can ever be reached.
struct Reachability {
  std::vector<bool> action_reachable;
  std::vector<std::vector<bool>> effect_reachable;  // per action, per conditional effect
  std::vector<bool> proposition_reached;
  // Final relaxed intervals, to judge goal numeric conditions.
  std::vector<double> lower, upper;
  std::vector<bool> defined;
  bool possible(const NumericCondition& condition) const;
};

Reachability explore(const Workspace& ws);

}  // namespace auvplan::model::grounding_detail
