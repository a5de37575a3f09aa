// A small deterministic random source for the object generator: SplitMix64,
// identical on every platform and standard library (std distributions are
// implementation-defined), so a seed always gives the same files.
#pragma once

#include <cstdint>

namespace gift {

class ObjectRandom {
 public:
  explicit ObjectRandom(std::uint64_t seed) : state_(seed) {}
  // Seeds for independent streams: (seed, a, b) -> a new generator.
  ObjectRandom(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0)
      : state_(seed ^ (0x9e3779b97f4a7c15ULL * (a + 1)) ^ (0xc2b2ae3d27d4eb4fULL * (b + 7))) {
    next();
  }

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi].
  int integer(int lo, int hi) { return lo + int(next() % std::uint64_t(hi - lo + 1)); }
  bool coin() { return (next() >> 63) != 0; }

 private:
  std::uint64_t state_;
};

}  // namespace gift
