#pragma once

// Named random-number streams: one independently seeded engine per purpose, so that a plugin
// drawing more (or fewer) numbers never shifts the numbers any other part of the model sees.

#include <cstdint>
#include <random>
#include <string_view>

namespace vertisim::kernel {

/// Derives one engine seed per purpose string ("demand", "service_times",
/// "plugin:wind.constant", ...) from a single master seed.
///
/// seed_for(purpose) = splitmix64(splitmix64(master_seed) XOR fnv1a64(purpose)), where fnv1a64
/// is 64-bit FNV-1a over the bytes of purpose and splitmix64 is the SplitMix64 output function
/// (add 0x9e3779b97f4a7c15, then the xor-shift-multiply finaliser). It is a pure function of
/// (master_seed, purpose): no state, no dependence on the order or number of streams created,
/// platform or standard library. std::mt19937_64 is fully specified by the standard, so
/// engine(purpose) yields the same raw numbers everywhere. (The std:: distributions are not
/// specified bit-for-bit; cross-platform repeatability needs a distribution implemented in-tree.)
class RandomStreams {
 public:
  explicit constexpr RandomStreams(std::uint64_t master_seed) noexcept
      : master_seed_(master_seed) {}

  constexpr std::uint64_t master_seed() const noexcept { return master_seed_; }

  /// The seed of the stream named purpose.
  constexpr std::uint64_t seed_for(std::string_view purpose) const noexcept {
    return splitmix64(splitmix64(master_seed_) ^ fnv1a64(purpose));
  }

  /// A fresh engine for the stream named purpose; every call returns the same sequence.
  std::mt19937_64 engine(std::string_view purpose) const {
    return std::mt19937_64(seed_for(purpose));
  }

  /// 64-bit FNV-1a hash of the bytes of text.
  static constexpr std::uint64_t fnv1a64(std::string_view text) noexcept {
    std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV offset basis
    for (const char c : text) {
      hash ^= static_cast<std::uint8_t>(c);
      hash *= 0x100000001b3ULL;  // FNV prime
    }
    return hash;
  }

  /// SplitMix64 output function of x (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
  static constexpr std::uint64_t splitmix64(std::uint64_t x) noexcept {
    std::uint64_t z = x + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t master_seed_;
};

}  // namespace vertisim::kernel
