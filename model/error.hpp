#pragma once
// The one exception family of auvplan. The program maps them to exit codes (architecture.md):
// InputError -> 2, anything else -> 3.
#include <stdexcept>
#include <string>

namespace auvplan::model {

// Bad input from the user: a malformed file, an ill-typed domain, an invalid mission.
class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// A parse error with its position; what() reads "FILE:LINE:COL: MESSAGE".
class ParseError : public InputError {
public:
  ParseError(std::string file, int line, int column, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }

private:
  std::string file_;
  int line_;
  int column_;
  std::string message_;
};

// A mistake in a domain or problem found when it is built (DSL) or checked (reader): names the action and
// parameter (or fluent / predicate) at fault.
class ModelError : public InputError {
public:
  using InputError::InputError;
};

}  // namespace auvplan::model
