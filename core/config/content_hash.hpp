#pragma once
// A stable content hash for cache keys and run ids: FNV-1a over 64 bits, as 16 hex digits.
// Stable across machines and runs (no std::hash); not a cryptographic hash. Callers hash a
// canonical text of everything that determines a result (e.g. a resolved YAML tree).

#include <cstdint>
#include <string>
#include <string_view>

namespace vertisim::config {

class ContentHash {
 public:
  // Adds `text` and a separator, so ("ab", "c") and ("a", "bc") differ.
  ContentHash& add(std::string_view text);
  ContentHash& add(double value);  // its shortest round-trip text
  std::string hex() const;

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

}  // namespace vertisim::config
