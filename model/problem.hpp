#pragma once
// A planning problem over a domain: objects, initial state, goal, metric.
#include <optional>
#include <string>
#include <vector>

#include "model/condition.hpp"
#include "model/expression.hpp"
#include "model/number.hpp"
#include "model/term.hpp"

namespace auvplan::model {

// (= (fluent args) value) in :init.
struct FluentValue {
  FluentTerm fluent;  // arguments are object names
  Number value;
  friend bool operator==(const FluentValue&, const FluentValue&) = default;
};

struct Metric {
  bool minimize = true;
  Expression expression;  // e.g. (total_time) or (total-cost)
  friend bool operator==(const Metric&, const Metric&) = default;
};

struct Problem {
  std::string name;
  std::string domain_name;
  std::vector<TypedName> objects;       // each with exactly one type
  std::vector<Atom> initial_atoms;      // ground atoms true initially
  std::vector<FluentValue> initial_values;
  Condition goal;
  std::optional<Metric> metric;

  friend bool operator==(const Problem&, const Problem&) = default;
};

}  // namespace auvplan::model
