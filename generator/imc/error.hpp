#pragma once
// The IMC codec's errors: bad bytes from a vehicle or a file (DecodeError) and a message too large for IMC's
// uint16_t sizes (EncodeError). Both are model::InputError, so the program reports them as bad input (exit 2).
#include "model/error.hpp"

namespace auvplan::imc {

class DecodeError : public model::InputError {
 public:
  using model::InputError::InputError;
};

class EncodeError : public model::InputError {
 public:
  using model::InputError::InputError;
};

}  // namespace auvplan::imc
