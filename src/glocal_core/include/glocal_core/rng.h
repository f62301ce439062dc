#pragma once
// A small, fast, seeded RNG (xoshiro256**) with its own integer and real mappings, so the same
// seed gives the same plan on every compiler and standard library (std distributions do not).
#include <cmath>
#include <cstdint>

namespace glocal {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) { reseed(seed); }

  void reseed(std::uint64_t seed) {
    // splitmix64 expands one seed into the four state words.
    for (auto& word : state_) {
      seed += 0x9E3779B97F4A7C15ULL;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
      word = z ^ (z >> 31);
    }
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; bias < 2^-32 for our n).
  std::uint32_t below(std::uint32_t n) { return scale(high32(), n); }
  // below(n) in two steps, for a caller that learns n only after drawing: below(n) is
  // scale(high32(), n).
  std::uint32_t high32() { return static_cast<std::uint32_t>(next() >> 32); }
  static std::uint32_t scale(std::uint32_t bits, std::uint32_t n) {
    return static_cast<std::uint32_t>((static_cast<std::uint64_t>(bits) * n) >> 32);
  }
  // Uniform integer in [lo, hi], lo <= hi.
  long long between(long long lo, long long hi) {
    const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<long long>(next() % span);
  }
  // Uniform real in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  bool chance(double p) { return uniform() < p; }
  // chance(p) as an integer comparison, for hot loops: chance(p) == below53(threshold53(p)) on
  // every draw. uniform() is u * 2^-53 for the integer u = next() >> 11, so uniform() < p exactly
  // when u < p * 2^53, i.e. when u < ceil(p * 2^53) (both sides exact; p in [0, 1]).
  static std::uint64_t threshold53(double p) { return static_cast<std::uint64_t>(std::ceil(std::ldexp(p, 53))); }
  bool below53(std::uint64_t threshold) { return (next() >> 11) < threshold; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
};

}  // namespace glocal
