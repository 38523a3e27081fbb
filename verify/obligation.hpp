#pragma once
// Proof obligations and their results, as plain values (no Z3 types): what was asked, what Z3 answered, and the
// counterexample when it answered "refuted".
#include <string>
#include <vector>

namespace auvplan::verify {

enum class Verdict { Proven, Refuted, Unknown };
// "proven", "refuted", "unknown".
std::string to_string(Verdict v);

struct Obligation {
  enum class Kind { Initialisation, Preservation };
  std::string name;       // "total_time_nonnegative/survey" or "total_time_nonnegative/init"
  Kind kind = Kind::Preservation;
  std::string invariant;  // the invariant (or assumption) this obligation is about
  std::string action;     // the action schema; empty for initialisation
  // The obligation as an SMT-LIB2 script ending in (check-sat).
  std::string smt2;
  // Z3's answer on `smt2` when the claim holds: "unsat" (the script asserts the claim's negation), except for
  // "assumptions/init", which asserts the assumptions themselves ("sat").
  std::string proven_answer = "unsat";
  friend bool operator==(const Obligation&, const Obligation&) = default;
};

// One value of the counterexample: a predicate or fluent applied to elements (or, for "?param", an action
// argument). `before` and `after` are the values in the state before and after the action (equal for statics;
// `after` is empty for initialisation obligations). Numbers are exact ("-1", "7/2").
struct CounterexampleValue {
  std::string name;                    // "auv_at", "total_time", "?from", "type.waypoint"
  std::vector<std::string> arguments;  // elements, e.g. {"waypoint!val!0"}
  std::string before;
  std::string after;
  friend bool operator==(const CounterexampleValue&, const CounterexampleValue&) = default;
};

struct SortUniverse {
  std::string sort;                   // "waypoint"
  std::vector<std::string> elements;  // {"waypoint!val!0", "waypoint!val!1"}
  friend bool operator==(const SortUniverse&, const SortUniverse&) = default;
};

struct Counterexample {
  std::vector<SortUniverse> universes;          // the objects of the counterexample problem, per sort
  std::vector<CounterexampleValue> arguments;   // the action's arguments ("?from" = element)
  std::vector<CounterexampleValue> values;      // every predicate and fluent on every element tuple
  bool truncated = false;                       // true when values were cut off at the reporting limit
  // The value entry for name(arguments...), or nullptr.
  const CounterexampleValue* find(const std::string& name, const std::vector<std::string>& arguments = {}) const;
  friend bool operator==(const Counterexample&, const Counterexample&) = default;
};

struct ObligationResult {
  Obligation obligation;
  Verdict verdict = Verdict::Unknown;
  Counterexample counterexample;  // filled when verdict == Refuted
  std::string reason;             // Z3's reason_unknown when verdict == Unknown
  // Proven, but only because the hypotheses (assumptions, invariants, precondition) contradict each other: the
  // action can never run in a state satisfying them, so the proof says nothing about it.
  bool vacuous = false;
  double time_s = 0.0;
};

// Human-readable multi-line text of a counterexample ("?from = waypoint!val!0", "total_time: 0 -> -1").
std::string describe(const Counterexample& c);

}  // namespace auvplan::verify
