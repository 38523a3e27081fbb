#include "generator/json_reader.hpp"

#include <cmath>

#include "model/error.hpp"

namespace auvplan::generator {

void throw_input_error(const std::string& source, const std::string& pointer, const std::string& message) {
  throw model::InputError(source + ": " + (pointer.empty() ? std::string("/") : pointer) + ": " + message);
}

std::string describe_json_type(const nlohmann::json& value) {
  if (value.is_null()) return "null";
  if (value.is_boolean()) return std::string("boolean ") + (value.get<bool>() ? "true" : "false");
  if (value.is_number()) return "number " + value.dump();
  if (value.is_string()) return "string " + value.dump();
  if (value.is_array()) return "an array";
  return "an object";
}

JsonObject::JsonObject(const nlohmann::json& value, std::string pointer, std::string source)
    : value_(value), pointer_(std::move(pointer)), source_(std::move(source)) {
  if (!value_.is_object()) throw_input_error(source_, pointer_, "expected an object, got " + describe_json_type(value_));
}

std::string JsonObject::child_pointer(const std::string& key) const {
  std::string escaped;
  for (char c : key) {
    if (c == '~') escaped += "~0";
    else if (c == '/') escaped += "~1";
    else escaped += c;
  }
  return pointer_ + "/" + escaped;
}

bool JsonObject::has(const std::string& key) const { return value_.contains(key); }

void JsonObject::fail(const std::string& key, const std::string& expected) const {
  const std::string got = has(key) ? ", got " + describe_json_type(value_.at(key)) : " (missing)";
  throw_input_error(source_, child_pointer(key), "expected " + expected + got);
}

const nlohmann::json& JsonObject::raw(const std::string& key) {
  known_.insert(key);
  if (!has(key)) throw_input_error(source_, child_pointer(key), "required key is missing");
  return value_.at(key);
}

double JsonObject::number(const std::string& key, std::optional<double> fallback) {
  known_.insert(key);
  if (!has(key)) {
    if (fallback) return *fallback;
    throw_input_error(source_, child_pointer(key), "required key is missing (expected a number)");
  }
  const nlohmann::json& v = value_.at(key);
  if (!v.is_number()) fail(key, "a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(key, "a finite number");
  return d;
}

double JsonObject::positive(const std::string& key, std::optional<double> fallback) {
  const double d = number(key, fallback);
  if (!(d > 0.0)) fail(key, "a number > 0");
  return d;
}

double JsonObject::non_negative(const std::string& key, std::optional<double> fallback) {
  const double d = number(key, fallback);
  if (!(d >= 0.0)) fail(key, "a number >= 0");
  return d;
}

int JsonObject::integer(const std::string& key, int minimum, std::optional<int> fallback) {
  known_.insert(key);
  if (!has(key)) {
    if (fallback) return *fallback;
    throw_input_error(source_, child_pointer(key), "required key is missing (expected an integer)");
  }
  const nlohmann::json& v = value_.at(key);
  if (!v.is_number_integer()) fail(key, "an integer >= " + std::to_string(minimum));
  const auto i = v.get<long long>();
  if (i < minimum || i > 1000000) fail(key, "an integer >= " + std::to_string(minimum) + " and <= 1000000");
  return static_cast<int>(i);
}

bool JsonObject::boolean(const std::string& key, std::optional<bool> fallback) {
  known_.insert(key);
  if (!has(key)) {
    if (fallback) return *fallback;
    throw_input_error(source_, child_pointer(key), "required key is missing (expected true or false)");
  }
  const nlohmann::json& v = value_.at(key);
  if (!v.is_boolean()) fail(key, "true or false");
  return v.get<bool>();
}

std::string JsonObject::string(const std::string& key, std::optional<std::string> fallback) {
  known_.insert(key);
  if (!has(key)) {
    if (fallback) return *fallback;
    throw_input_error(source_, child_pointer(key), "required key is missing (expected a string)");
  }
  const nlohmann::json& v = value_.at(key);
  if (!v.is_string()) fail(key, "a string");
  return v.get<std::string>();
}

JsonObject JsonObject::object(const std::string& key) { return JsonObject(raw(key), child_pointer(key), source_); }

std::optional<JsonObject> JsonObject::optional_object(const std::string& key) {
  known_.insert(key);
  if (!has(key)) return std::nullopt;
  return JsonObject(value_.at(key), child_pointer(key), source_);
}

void JsonObject::finish() const {
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    if (known_.count(it.key()) == 0) {
      std::string allowed;
      for (const std::string& k : known_) allowed += (allowed.empty() ? "" : ", ") + k;
      throw_input_error(source_, child_pointer(it.key()), "unknown key (expected one of: " + allowed + ")");
    }
  }
}

}  // namespace auvplan::generator
