#include "planner/compiled_expression.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

#include "model/error.hpp"

namespace auvplan::planner {

double planner_value(const model::Number& n) {
  if (!std::isfinite(n.value()))
    throw model::InputError("number " + n.text() + " is beyond the planner's double range (|x| < 1.8e308); " +
                            "auvplan validate checks plans for it exactly");
  return n.value();
}

using model::ArithmeticOp;
using model::GroundExpression;

double LinearForm::coefficient(int variable) const {
  for (const auto& [v, c] : terms)
    if (v == variable) return c;
  return 0.0;
}

namespace {

struct Linear {
  double constant = 0.0;
  std::map<int, double> terms;
  bool is_constant() const { return terms.empty(); }
};

Linear scaled(Linear a, double k) {
  a.constant *= k;
  for (auto& [v, c] : a.terms) c *= k;
  return a;
}

void add_into(Linear& a, const Linear& b, double sign) {
  a.constant += sign * b.constant;
  for (const auto& [v, c] : b.terms) a.terms[v] += sign * c;
}

std::optional<Linear> linear(const GroundExpression& e) {
  switch (e.kind) {
    case GroundExpression::Kind::Constant: return Linear{planner_value(e.constant), {}};
    case GroundExpression::Kind::Variable: return Linear{0.0, {{e.variable, 1.0}}};
    case GroundExpression::Kind::Arithmetic: break;
  }
  std::vector<Linear> ops;
  for (const auto& o : e.operands) {
    auto l = linear(o);
    if (!l) return std::nullopt;
    ops.push_back(std::move(*l));
  }
  if (ops.empty()) return std::nullopt;
  switch (e.op) {
    case ArithmeticOp::Add: {
      Linear r;
      for (const auto& o : ops) add_into(r, o, 1.0);
      return r;
    }
    case ArithmeticOp::Subtract: {
      if (ops.size() == 1) return scaled(ops[0], -1.0);
      Linear r = ops[0];
      for (std::size_t i = 1; i < ops.size(); ++i) add_into(r, ops[i], -1.0);
      return r;
    }
    case ArithmeticOp::Negate: return scaled(ops[0], -1.0);
    case ArithmeticOp::Multiply: {
      Linear r = ops[0];
      for (std::size_t i = 1; i < ops.size(); ++i) {
        if (ops[i].is_constant()) {
          r = scaled(r, ops[i].constant);
        } else if (r.is_constant()) {
          r = scaled(ops[i], r.constant);
        } else {
          return std::nullopt;
        }
      }
      return r;
    }
    case ArithmeticOp::Divide: {
      if (ops.size() != 2 || !ops[1].is_constant() || ops[1].constant == 0.0) return std::nullopt;
      return scaled(ops[0], 1.0 / ops[1].constant);
    }
  }
  return std::nullopt;
}

void emit(const GroundExpression& e, std::span<const int> slot_of, std::vector<CompiledExpression::Instruction>& out,
          int depth, int& max_depth) {
  using Op = CompiledExpression::Op;
  max_depth = std::max(max_depth, depth + 1);
  if (max_depth > CompiledExpression::kMaxDepth) throw model::InputError("numeric expression nested too deeply");
  switch (e.kind) {
    case GroundExpression::Kind::Constant: out.push_back({Op::Constant, -1, planner_value(e.constant)}); return;
    case GroundExpression::Kind::Variable: {
      if (e.variable < 0 || static_cast<std::size_t>(e.variable) >= slot_of.size() || slot_of[e.variable] < 0)
        throw model::InputError("numeric expression reads variable " + std::to_string(e.variable) +
                                " that has no state slot");
      out.push_back({Op::Load, slot_of[e.variable], 0.0});
      return;
    }
    case GroundExpression::Kind::Arithmetic: break;
  }
  if (e.operands.empty()) throw model::InputError("arithmetic expression without operands");
  Op op = Op::Add;
  switch (e.op) {
    case ArithmeticOp::Add: op = Op::Add; break;
    case ArithmeticOp::Subtract: op = Op::Subtract; break;
    case ArithmeticOp::Multiply: op = Op::Multiply; break;
    case ArithmeticOp::Divide: op = Op::Divide; break;
    case ArithmeticOp::Negate: op = Op::Negate; break;
  }
  emit(e.operands[0], slot_of, out, depth, max_depth);
  if (op == Op::Negate || (op == Op::Subtract && e.operands.size() == 1)) {
    if (e.operands.size() != 1) throw model::InputError("unary minus with several operands");
    out.push_back({Op::Negate, -1, 0.0});
    return;
  }
  if (e.operands.size() < 2 && (op == Op::Divide)) throw model::InputError("division needs two operands");
  for (std::size_t i = 1; i < e.operands.size(); ++i) {  // left fold keeps the stack shallow
    emit(e.operands[i], slot_of, out, depth + 1, max_depth);
    out.push_back({op, -1, 0.0});
  }
}

}  // namespace

std::optional<LinearForm> difference_form(const model::NumericCondition& condition) {
  GroundExpression diff;
  diff.kind = GroundExpression::Kind::Arithmetic;
  diff.op = model::ArithmeticOp::Subtract;
  diff.operands = {condition.lhs, condition.rhs};
  return linear_form(diff);
}

std::vector<double> implied_signs(model::Comparison comparison) {
  switch (comparison) {
    case model::Comparison::Greater:
    case model::Comparison::GreaterEqual:
      return {1.0};
    case model::Comparison::Less:
    case model::Comparison::LessEqual:
      return {-1.0};
    case model::Comparison::Equal:
      return {1.0, -1.0};
  }
  return {};
}

std::optional<LinearForm> linear_form(const GroundExpression& e) {
  auto l = linear(e);
  if (!l) return std::nullopt;
  LinearForm f;
  f.constant = l->constant;
  for (const auto& [v, c] : l->terms)
    if (c != 0.0) f.terms.emplace_back(v, c);
  return f;
}

CompiledExpression CompiledExpression::constant(double v) {
  CompiledExpression e;
  e.program_[0].value = v;
  return e;
}

CompiledExpression CompiledExpression::compile(const GroundExpression& e, std::span<const int> slot_of) {
  CompiledExpression c;
  c.program_.clear();
  int max_depth = 0;
  emit(e, slot_of, c.program_, 0, max_depth);
  return c;
}

namespace {
// PDDL: a division by zero is undefined, as an undefined fluent: NaN, which compares false and makes an effect
// inapplicable (x / 0 in IEEE arithmetic would be an infinity that satisfies (>= (/ x 0) 1)).
double divide(double a, double b) { return b == 0.0 ? std::numeric_limits<double>::quiet_NaN() : a / b; }
template <class T>
T divide(const T& a, const T& b) {
  return a / b;
}

template <class T, class Load>
T run(const std::vector<CompiledExpression::Instruction>& program, Load load) {
  using Op = CompiledExpression::Op;
  std::array<T, CompiledExpression::kMaxDepth + 1> stack;
  int top = -1;
  for (const auto& in : program) {
    switch (in.op) {
      case Op::Constant: stack[++top] = T(in.value); break;
      case Op::Load: stack[++top] = load(in.slot); break;
      case Op::Add: stack[top - 1] = stack[top - 1] + stack[top]; --top; break;
      case Op::Subtract: stack[top - 1] = stack[top - 1] - stack[top]; --top; break;
      case Op::Multiply: stack[top - 1] = stack[top - 1] * stack[top]; --top; break;
      case Op::Divide: stack[top - 1] = divide(stack[top - 1], stack[top]); --top; break;
      case Op::Negate: stack[top] = -stack[top]; break;
    }
  }
  return stack[0];
}
}  // namespace

double CompiledExpression::evaluate(const double* values) const {
  if (program_.size() == 1) {
    const auto& in = program_[0];
    return in.op == Op::Load ? values[in.slot] : in.value;
  }
  return run<double>(program_, [values](int s) { return values[s]; });
}

Interval CompiledExpression::evaluate(const Interval* bounds) const {
  struct IV {
    Interval i;
    IV() = default;
    explicit IV(double v) : i(Interval::point(v)) {}
    IV(Interval x) : i(x) {}
    IV operator+(const IV& o) const { return i + o.i; }
    IV operator-(const IV& o) const { return i - o.i; }
    IV operator*(const IV& o) const { return i * o.i; }
    IV operator/(const IV& o) const { return i / o.i; }
    IV operator-() const { return -i; }
  };
  return run<IV>(program_, [bounds](int s) { return IV(bounds[s]); }).i;
}

std::vector<int> CompiledExpression::slots() const {
  std::vector<int> s;
  for (const auto& in : program_)
    if (in.op == Op::Load) s.push_back(in.slot);
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

}  // namespace auvplan::planner
