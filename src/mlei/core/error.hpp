#pragma once
// Error types. Every error message names what is wrong (the option, the file and line, the value).
#include <stdexcept>
#include <string>

namespace mlei {

/// Base of all errors thrown by mlei.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input from the caller: a wrong dimension, a NaN reward, a malformed file, a bad option.
class InputError : public Error {
 public:
  using Error::Error;
};

/// A numerical failure that survived the safeguards (e.g. a kernel matrix that stays
/// non-positive-definite after the bounded jitter escalation).
class NumericalError : public Error {
 public:
  using Error::Error;
};

/// A long job stopped early at the user's request (SIGINT, SIGTERM) after saving its state; the
/// message says what was kept and how to continue.
class Interrupted : public Error {
 public:
  using Error::Error;
};

/// Throws InputError(message) unless condition holds.
inline void require(bool condition, const std::string& message) {
  if (!condition) throw InputError(message);
}

}  // namespace mlei
