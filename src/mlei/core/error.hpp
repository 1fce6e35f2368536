#pragma once
// Error types. Every error message names what is wrong (the option, the file and line, the value).
#include <cctype>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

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

/// `message` with every library name in it (an options field, e.g. "ArchiveImportOptions::bins",
/// which is what the library's messages name, for C++ callers) replaced by a front end's own
/// spelling of it: the command line's flag, Python's keyword. A name is replaced only where it is
/// whole (not followed by more of an identifier).
inline std::string respell(std::string message, const std::vector<std::pair<std::string, std::string>>& spellings) {
  for (const auto& [name, spelling] : spellings) {
    for (std::size_t at = message.find(name); at != std::string::npos; at = message.find(name, at)) {
      const std::size_t end = at + name.size();
      const bool whole = end == message.size() || !(std::isalnum(static_cast<unsigned char>(message[end])) ||
                                                    message[end] == '_');
      if (!whole) {
        at = end;
        continue;
      }
      message.replace(at, name.size(), spelling);
      at += spelling.size();
    }
  }
  return message;
}

}  // namespace mlei
