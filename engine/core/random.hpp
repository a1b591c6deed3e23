#pragma once
// Deterministic random numbers for WalkLab.
//
// Every random draw in WalkLab derives from a seed built by `derive_seed(run seed, generation,
// individual, purpose)`, so a run gives the same result on any number of threads or machines.
// We use our own generator (xoshiro256**) and our own normal deviates instead of <random>'s
// distributions, whose algorithms differ between standard libraries.
#include <cmath>
#include <cstdint>

namespace walklab {

/// SplitMix64 step: a good 64-bit mixer, used to seed and to combine seeds.
constexpr std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// A seed for one purpose of one individual of one generation of one run.
constexpr std::uint64_t derive_seed(std::uint64_t run_seed, std::uint64_t a = 0,
                                    std::uint64_t b = 0, std::uint64_t c = 0) {
  std::uint64_t s = run_seed;
  std::uint64_t h = splitmix64(s);
  for (std::uint64_t part : {a, b, c}) {
    s = h ^ (part + 0x632BE59BD9B4E019ULL);
    h = splitmix64(s);
  }
  return h;
}

/// xoshiro256** (Blackman & Vigna): fast, small state, passes BigCrush.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    for (auto& word : state_) word = splitmix64(seed);
  }

  std::uint64_t next_u64() {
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

  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; bias < 2^-64 n).
  std::uint64_t below(std::uint64_t n) {
    return static_cast<std::uint64_t>((static_cast<unsigned __int128>(next_u64()) * n) >> 64);
  }
  /// True with probability p.
  bool chance(double p) { return uniform() < p; }
  /// Standard normal deviate (Marsaglia's polar method, no cached second value so that the
  /// stream position depends only on the number of calls).
  double normal() {
    for (;;) {
      const double u = 2.0 * uniform() - 1.0;
      const double v = 2.0 * uniform() - 1.0;
      const double s = u * u + v * v;
      if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * std::log(s) / s);
    }
  }
  double normal(double mean, double sd) { return mean + sd * normal(); }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
};

}  // namespace walklab
