#include "planner/compiled_expression.hpp"

#include <cmath>
#include <doctest/doctest.h>

#include "test_tasks.hpp"

using namespace auvplan::planner;
using namespace auvplan::planner::test;

TEST_CASE("compiled expressions evaluate like the expression tree") {
  // (leg + 2 u) / speed with leg = var 0, u = var 1, speed = var 2 mapped to slots 2, 0, 1
  const auto e = div(add(var(0), mul(num(2), var(1))), var(2));
  const std::vector<int> slot_of = {2, 0, 1};
  const auto c = CompiledExpression::compile(e, slot_of);
  const double values[3] = {6.31, 1.2, 356.27};  // u, speed, leg
  CHECK(c.evaluate(values) == doctest::Approx((356.27 + 2 * 6.31) / 1.2));
  CHECK(c.slots() == std::vector<int>{0, 1, 2});
  CHECK_FALSE(c.is_constant());
  const double undefined[3] = {std::nan(""), 1.2, 356.27};
  CHECK(std::isnan(c.evaluate(undefined)));
}

TEST_CASE("n-ary sums, unary minus and constants") {
  const auto e = op(auvplan::model::ArithmeticOp::Add, {num(1), num(2), var(0), op(auvplan::model::ArithmeticOp::Negate, {var(0)})});
  const std::vector<int> slot_of = {0};
  const double v[1] = {5};
  CHECK(CompiledExpression::compile(e, slot_of).evaluate(v) == 3.0);
  CHECK(CompiledExpression::compile(num(7.5), slot_of).is_constant());
  CHECK(CompiledExpression::compile(num(7.5), slot_of).constant_value() == 7.5);
}

TEST_CASE("reading a variable without slot is an input error") {
  const std::vector<int> slot_of = {-1};
  CHECK_THROWS_AS(CompiledExpression::compile(var(0), slot_of), auvplan::model::InputError);
}

TEST_CASE("interval evaluation bounds every value") {
  const auto e = div(add(num(356.27), mul(num(2), var(0))), num(1.2));
  const std::vector<int> slot_of = {0};
  const Interval b[1] = {{0.0, Interval::kInf}};
  const Interval r = CompiledExpression::compile(e, slot_of).evaluate(b);
  CHECK(r.lo == doctest::Approx(356.27 / 1.2));
  CHECK(r.hi == Interval::kInf);
  const Interval z[1] = {{-1.0, 1.0}};
  const Interval q = CompiledExpression::compile(div(num(1), var(0)), slot_of).evaluate(z);
  CHECK(q == Interval::all());  // divisor may be zero
  const Interval e1[1] = {Interval::empty()};
  CHECK(CompiledExpression::compile(var(0), slot_of).evaluate(e1).is_empty());
}

TEST_CASE("linear forms") {
  const auto l = linear_form(sub(div(add(var(3), mul(num(2), var(1))), num(4)), var(3)));
  REQUIRE(l.has_value());
  CHECK(l->constant == 0.0);
  CHECK(l->coefficient(1) == 0.5);
  CHECK(l->coefficient(3) == -0.75);
  CHECK(l->terms.size() == 2);
  CHECK_FALSE(linear_form(mul(var(0), var(1))).has_value());
  CHECK_FALSE(linear_form(div(num(1), var(1))).has_value());
  const auto k = linear_form(mul(num(3), add(num(1), var(0))));
  REQUIRE(k.has_value());
  CHECK(k->constant == 3.0);
  CHECK(k->coefficient(0) == 3.0);
}

TEST_CASE("a division by zero is undefined (NaN), not an infinity") {
  const std::vector<int> slot_of = {0};
  const auto c = CompiledExpression::compile(div(var(0), num(0)), slot_of);
  const double two[1] = {2.0}, zero[1] = {0.0};
  CHECK(std::isnan(c.evaluate(two)));  // IEEE: +inf, which would satisfy (>= (/ x 0) 1)
  CHECK(std::isnan(c.evaluate(zero)));
  const auto by_variable = CompiledExpression::compile(div(num(1), var(0)), slot_of);
  CHECK(std::isnan(by_variable.evaluate(zero)));
  CHECK(by_variable.evaluate(two) == 0.5);
}
