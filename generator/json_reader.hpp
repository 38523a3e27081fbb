#pragma once
// Strict reading of a JSON object: typed fields with range checks, unknown keys rejected, every error naming the
// JSON pointer of the value and what was expected (model::InputError).
#include <functional>
#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace auvplan::generator {

class JsonObject {
public:
  // Throws unless `value` is an object.
  JsonObject(const nlohmann::json& value, std::string pointer, std::string source);

  const std::string& pointer() const { return pointer_; }
  std::string child_pointer(const std::string& key) const;
  bool has(const std::string& key) const;
  // Lists `key` among the allowed ones (for optional keys read only when present).
  void allow(const std::string& key) const { known_.insert(key); }
  const nlohmann::json& raw(const std::string& key);  // marks the key as known; throws when absent

  double number(const std::string& key, std::optional<double> fallback = std::nullopt);
  double positive(const std::string& key, std::optional<double> fallback = std::nullopt);     // > 0
  double non_negative(const std::string& key, std::optional<double> fallback = std::nullopt); // >= 0
  int integer(const std::string& key, int minimum, std::optional<int> fallback = std::nullopt);
  bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt);
  std::string string(const std::string& key, std::optional<std::string> fallback = std::nullopt);
  JsonObject object(const std::string& key);  // required
  std::optional<JsonObject> optional_object(const std::string& key);

  // Rejects keys that were never asked for.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;

private:
  const nlohmann::json& value_;
  std::string pointer_;
  std::string source_;
  mutable std::set<std::string> known_;
};

// "<source>: <pointer>: <message>"; the one format of mission errors.
[[noreturn]] void throw_input_error(const std::string& source, const std::string& pointer, const std::string& message);
std::string describe_json_type(const nlohmann::json& value);

}  // namespace auvplan::generator
