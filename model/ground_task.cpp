#include "model/ground_task.hpp"

namespace auvplan::model {

std::string GroundAction::to_string() const {
  std::string s = "(" + schema;
  for (const auto& a : arguments) s += " " + a;
  return s + ")";
}

}  // namespace auvplan::model
