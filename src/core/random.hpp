// Counter-based random numbers (STYLE.md "Habits"; docs/PHYSICS.md section 7).
//
// Every random number is a pure function of (seed, stream, counter): the
// Philox-4x32-10 block cipher of Salmon et al., "Parallel random numbers: as
// easy as 1, 2, 3" (SC'11), the generator HOOMD-blue uses. There is no hidden
// state, so the numbers drawn for particle i depend only on the seed and on i,
// never on the thread count, the loop order or how many particles exist.
//
//   seed     the user's seed (Philox key, 64 bits)
//   stream   what the numbers are for (diameters, shuffle, velocity jitter,
//            ...): separate streams give independent sequences
//   counter  which number of that stream, usually the particle index
//
// uniform01(seed, stream, c) and standard_normal(seed, stream, c) read the same
// Philox block, so give different purposes different streams, never
// different functions on one stream.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace finepack {

using PhiloxBlock = std::array<std::uint32_t, 4>;
using PhiloxKey = std::array<std::uint32_t, 2>;

// The Philox-4x32-10 bijection; checked against Random123's known-answer
// vectors in tests/test_insertion_random.cpp.
constexpr PhiloxBlock philox4x32_10(PhiloxBlock ctr, PhiloxKey key) {
  constexpr std::uint32_t kM0 = 0xD2511F53u;
  constexpr std::uint32_t kM1 = 0xCD9E8D57u;
  constexpr std::uint32_t kW0 = 0x9E3779B9u;  // golden ratio
  constexpr std::uint32_t kW1 = 0xBB67AE85u;  // sqrt(3) - 1
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      key[0] += kW0;
      key[1] += kW1;
    }
    const std::uint64_t p0 = static_cast<std::uint64_t>(kM0) * ctr[0];
    const std::uint64_t p1 = static_cast<std::uint64_t>(kM1) * ctr[2];
    const auto hi0 = static_cast<std::uint32_t>(p0 >> 32);
    const auto lo0 = static_cast<std::uint32_t>(p0);
    const auto hi1 = static_cast<std::uint32_t>(p1 >> 32);
    const auto lo1 = static_cast<std::uint32_t>(p1);
    ctr = {hi1 ^ ctr[1] ^ key[0], lo1, hi0 ^ ctr[3] ^ key[1], lo0};
  }
  return ctr;
}

// The 128 random bits of (seed, stream, counter), as two 64-bit words.
struct RandomBits {
  std::uint64_t a = 0;
  std::uint64_t b = 0;
};

constexpr RandomBits random_bits(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter) {
  const PhiloxBlock ctr = {
      static_cast<std::uint32_t>(counter), static_cast<std::uint32_t>(counter >> 32),
      static_cast<std::uint32_t>(stream), static_cast<std::uint32_t>(stream >> 32)};
  const PhiloxKey key = {static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)};
  const PhiloxBlock out = philox4x32_10(ctr, key);
  return {(static_cast<std::uint64_t>(out[1]) << 32) | out[0],
          (static_cast<std::uint64_t>(out[3]) << 32) | out[2]};
}

// The top 53 bits of a word as a double in [0, 1): every value is a multiple
// of 2^-53, the full resolution of a double's mantissa.
constexpr double bits_to_unit(std::uint64_t w) { return static_cast<double>(w >> 11) * 0x1.0p-53; }

// Uniform in [0, 1) with 53-bit resolution.
constexpr double uniform01(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter) {
  return bits_to_unit(random_bits(seed, stream, counter).a);
}

// Standard normal by Box-Muller from the two uniforms of one Philox block.
// 1 - u lies in (0, 1], so the logarithm is always finite.
inline double standard_normal(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter) {
  const RandomBits bits = random_bits(seed, stream, counter);
  const double u1 = 1.0 - bits_to_unit(bits.a);
  const double u2 = bits_to_unit(bits.b);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// A sequential view of one (seed, stream) for algorithms that consume numbers
// one after another (Fisher-Yates shuffles). Still reproducible: the k-th call
// reads counter k. Satisfies UniformRandomBitGenerator, but do not pass it to
// std::shuffle or std::*_distribution: their algorithms differ between
// standard libraries, which would make results platform-dependent.
class CounterRng {
 public:
  using result_type = std::uint64_t;

  constexpr CounterRng(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter = 0)
      : seed_(seed), stream_(stream), counter_(counter) {}

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

  constexpr result_type operator()() { return random_bits(seed_, stream_, counter_++).a; }
  constexpr double uniform01() { return bits_to_unit((*this)()); }
  double normal() { return standard_normal(seed_, stream_, counter_++); }

  // Uniform integer in [0, n), n > 0, without modulo bias: words below
  // 2^64 mod n are rejected so every residue has the same number of
  // preimages.
  constexpr std::uint64_t below(std::uint64_t n) {
    const std::uint64_t threshold = (0 - n) % n;  // == 2^64 mod n
    for (;;) {
      const std::uint64_t w = (*this)();
      if (w >= threshold) return w % n;
    }
  }

  [[nodiscard]] constexpr std::uint64_t counter() const { return counter_; }

 private:
  std::uint64_t seed_;
  std::uint64_t stream_;
  std::uint64_t counter_;
};

}  // namespace finepack
