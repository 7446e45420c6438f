#pragma once
// The random engine of a run. std::mt19937_64's output sequence is fixed by the C++ standard, but the
// standard distributions are not; these draws are written out so that a seed gives the same world,
// noise and plan on every standard library.
#include <cstdint>
#include <random>

namespace scx::core {

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi] (inclusive).
  int uniformInt(int lo, int hi) { return lo + static_cast<int>(uniform() * static_cast<double>(hi - lo + 1)); }
  bool bernoulli(double p) { return uniform() < p; }
  // Standard normal by Box-Muller.
  double normal();
  // An independent child engine, e.g. one per room or per frame.
  Rng split() { return Rng(engine_()); }
  uint64_t next() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace scx::core
