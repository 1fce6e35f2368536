#pragma once
// FNV-1a, a stable 64-bit hash of bytes: the same value on every machine and in every run, for
// checksums of files and seeds derived from names (not for adversarial input).
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace mlei {

class Fnv1a {
 public:
  static constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ULL;
  explicit Fnv1a(std::uint64_t basis = kOffsetBasis) : value_(basis) {}

  Fnv1a& add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) value_ = (value_ ^ bytes[i]) * 0x100000001b3ULL;
    return *this;
  }
  Fnv1a& add(std::string_view text) { return add(text.data(), text.size()); }
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_;
};

inline std::uint64_t fnv1a(const void* data, std::size_t size) { return Fnv1a().add(data, size).value(); }
inline std::uint64_t fnv1a(std::string_view text) { return Fnv1a().add(text).value(); }

}  // namespace mlei
