#pragma once
// auvplan's JSON form of an IMC message (not an IMC standard; no IMC tool reads it; docs/system.md): an object with
// "abbrev" (the message name) and every field by its IMC name; numbers as numbers (fp32_t fields printed at float
// precision), enumerations by name ("DEPTH"), bitfields as their names joined by "|" ("FLG_WAIT_AT_SURFACE", ""
// for none), a message field as an object or null, a message list as an array of objects.
#include <nlohmann/json.hpp>

#include "generator/imc/message.hpp"

namespace auvplan::imc {

nlohmann::json to_json(const Message& message);

}  // namespace auvplan::imc
