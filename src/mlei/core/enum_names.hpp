#pragma once
// An enum's names written once: one table of (value, name) pairs gives both the parser, whose
// error lists the names, and to_string. A value may have several names (aliases); the first is
// the one written, and the error lists only that one.
//
//   constexpr NameTable<Kind, 2> kKinds{{{Kind::kEi, "ei"}, {Kind::kUcb, "ucb"}}};
//   Kind parse_kind(const std::string& s) { return parse_name(kKinds, s, "acquisition"); }
//   std::string to_string(Kind k) { return name_of(kKinds, k); }
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

#include "mlei/core/error.hpp"

namespace mlei {

template <class E, std::size_t N>
using NameTable = std::array<std::pair<E, std::string_view>, N>;

/// The value named `name`; throws InputError "unknown WHAT 'NAME' (expected a, b or c)".
template <class E, std::size_t N>
E parse_name(const NameTable<E, N>& table, const std::string& name, const std::string& what) {
  for (const auto& [value, n] : table)
    if (n == name) return value;
  std::string expected;
  std::size_t listed = 0, total = 0;
  for (std::size_t i = 0; i < N; ++i) {  // one name per value: aliases are not listed
    bool first = true;
    for (std::size_t j = 0; j < i; ++j) first = first && table[j].first != table[i].first;
    total += first;
  }
  for (std::size_t i = 0; i < N; ++i) {
    bool first = true;
    for (std::size_t j = 0; j < i; ++j) first = first && table[j].first != table[i].first;
    if (!first) continue;
    ++listed;
    expected += (listed == 1 ? "" : listed == total ? " or " : ", ") + std::string(table[i].second);
  }
  throw InputError("unknown " + what + " '" + name + "' (expected " + expected + ")");
}

/// The same, the error prefixed with "WHERE: " (the option, flag or file that gave the name).
template <class E, std::size_t N>
E parse_name(const NameTable<E, N>& table, const std::string& name, const std::string& what, const std::string& where) {
  try {
    return parse_name(table, name, what);
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
}

/// The first name of `value` ("?" if the table lacks it).
template <class E, std::size_t N>
std::string name_of(const NameTable<E, N>& table, E value) {
  for (const auto& [v, n] : table)
    if (v == value) return std::string(n);
  return "?";
}

}  // namespace mlei
