#include "model/domain.hpp"

#include <algorithm>

namespace auvplan::model {

namespace {
template <typename T>
const T* find_named(const std::vector<T>& items, std::string_view name) {
  const auto it = std::find_if(items.begin(), items.end(), [&](const T& item) { return item.name == name; });
  return it == items.end() ? nullptr : &*it;
}
}  // namespace

const PredicateDecl* Domain::find_predicate(std::string_view name) const { return find_named(predicates, name); }
const FunctionDecl* Domain::find_function(std::string_view name) const { return find_named(functions, name); }
const Action* Domain::find_action(std::string_view name) const { return find_named(actions, name); }
const TypeDecl* Domain::find_type(std::string_view name) const { return find_named(types, name); }

bool Domain::is_subtype(std::string_view type, std::string_view ancestor) const {
  if (ancestor == "object") return true;
  // Bounded walk: a cyclic hierarchy (rejected by the reader and the DSL) must not loop forever here.
  std::string current(type);
  for (std::size_t steps = 0; steps <= types.size(); ++steps) {
    if (current == ancestor) return true;
    const TypeDecl* decl = find_type(current);
    if (decl == nullptr || decl->parent == current) return false;
    current = decl->parent;
  }
  return false;
}

}  // namespace auvplan::model
