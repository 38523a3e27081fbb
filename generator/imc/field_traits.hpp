#pragma once
// Compile-time tests on the field types of the message tables, shared by the codec and the JSON form (each visits
// every field through visit_fields and dispatches on its type).
#include <type_traits>
#include <vector>

namespace auvplan::imc::detail {

// A message list (std::vector of a message or of PathPoint).
template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};

// False for every type: a static_assert on it fails only where a field type has no branch.
template <class>
struct Unsupported : std::false_type {};

}  // namespace auvplan::imc::detail
