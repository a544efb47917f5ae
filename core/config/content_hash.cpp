#include "config/content_hash.hpp"

#include <charconv>
#include <cstdio>

namespace vertisim::config {

ContentHash& ContentHash::add(std::string_view text) {
  const auto mix = [this](unsigned char c) {
    state_ ^= c;
    state_ *= 0x100000001b3ULL;
  };
  for (char c : text) mix(static_cast<unsigned char>(c));
  mix(0x1f);  // unit separator
  return *this;
}

ContentHash& ContentHash::add(double value) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return add(std::string_view(buf, static_cast<std::size_t>(r.ptr - buf)));
}

std::string ContentHash::hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(state_));
  return buf;
}

}  // namespace vertisim::config
