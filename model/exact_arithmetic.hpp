#pragma once
// Exact (rational) evaluation of variable-free ground expressions; Boost.Multiprecision stays in the .cpp.
#include <optional>

#include "model/ground_task.hpp"

namespace auvplan::model {

// True when the expression reads no numeric variable.
bool is_constant(const GroundExpression& expression);

// Decides lhs <comparison> rhs exactly for variable-free expressions; nullopt when an operand reads a variable or
// divides by zero (the value is undefined).
std::optional<bool> compare_exactly(Comparison comparison, const GroundExpression& lhs, const GroundExpression& rhs);

}  // namespace auvplan::model
