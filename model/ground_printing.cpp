#include "model/ground_printing.hpp"

#include "model/pddl_symbols.hpp"

namespace auvplan::model {

namespace {

std::string name_of(const std::vector<std::string>& table, int id, const char* what) {
  if (id >= 0 && static_cast<std::size_t>(id) < table.size()) return table[static_cast<std::size_t>(id)];
  return std::string("(?") + what + " " + std::to_string(id) + ")";
}

// The literals of a conjunction, each as its own string.
std::vector<std::string> literals(const GroundConjunction& c, const GroundNames& names) {
  std::vector<std::string> out;
  for (const PropositionId p : c.positive) out.push_back(name_of(names.propositions, p, "proposition"));
  for (const PropositionId p : c.negative) out.push_back("(not " + name_of(names.propositions, p, "proposition") + ")");
  for (const auto& n : c.numeric) out.push_back(to_string(n, names));
  return out;
}

std::string conjunction_text(const std::vector<std::string>& parts) {
  if (parts.size() == 1) return parts.front();
  std::string s = "(and";
  for (const auto& p : parts) s += " " + p;
  return s + ")";
}

std::vector<std::string> effect_parts(const GroundEffects& e, const GroundNames& names) {
  std::vector<std::string> out;
  for (const PropositionId p : e.add) out.push_back(name_of(names.propositions, p, "proposition"));
  for (const PropositionId p : e.del) out.push_back("(not " + name_of(names.propositions, p, "proposition") + ")");
  for (const auto& n : e.numeric) out.push_back(to_string(n, names));
  return out;
}

}  // namespace

std::string to_string(Comparison comparison) {
  return pddl_symbol(comparison);
}

std::string to_string(NumericOp op) {
  return pddl_symbol(op);
}

std::string to_string(const GroundExpression& e, const GroundNames& names) {
  switch (e.kind) {
    case GroundExpression::Kind::Constant:
      return e.constant.canonical();
    case GroundExpression::Kind::Variable:
      return name_of(names.numeric_variables, e.variable, "variable");
    case GroundExpression::Kind::Arithmetic:
      break;
  }
  std::string s = std::string("(") + pddl_symbol(e.op);
  for (const auto& operand : e.operands) s += " " + to_string(operand, names);
  return s + ")";
}

std::string to_string(const NumericCondition& c, const GroundNames& names) {
  return "(" + to_string(c.comparison) + " " + to_string(c.lhs, names) + " " + to_string(c.rhs, names) + ")";
}

std::string to_string(const GroundConjunction& c, const GroundNames& names) {
  return conjunction_text(literals(c, names));
}

std::string to_string(const NumericEffect& e, const GroundNames& names) {
  return "(" + to_string(e.op) + " " + name_of(names.numeric_variables, e.target, "variable") + " " +
         to_string(e.value, names) + ")";
}

std::string to_string(const GroundEffects& e, const GroundNames& names) {
  return conjunction_text(effect_parts(e, names));
}

std::string to_string(const GroundAction& a, const GroundNames& names) {
  std::string s = a.to_string() + "\n";
  s += "  :precondition " + to_string(a.precondition, names) + "\n";
  s += "  :effect " + to_string(a.effects, names) + "\n";
  for (const auto& ce : a.conditional_effects)
    s += "  (when " + to_string(ce.condition, names) + " " + to_string(ce.effects, names) + ")\n";
  return s;
}

}  // namespace auvplan::model
