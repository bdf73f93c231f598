// A small deterministic random number generator (SplitMix64 seeding + xoshiro256**).
//
// Unlike std:: distributions, its output is the same on every platform and standard library, so
// "same bytes for the same seed" holds everywhere. Not thread-safe: one Rng per thread or task;
// derive independent streams with Rng::ForTask(seed, k).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace hairgan {

class Rng {
 public:
  explicit Rng(uint64_t seed);
  // An independent stream for task k of a seeded job (e.g. hairstyle k of a run with seed s).
  static Rng ForTask(uint64_t seed, uint64_t task);

  uint64_t NextU64();
  double Uniform();                      // [0, 1)
  double Uniform(double lo, double hi);  // [lo, hi)
  int UniformInt(int n);                 // [0, n), n ≥ 1
  double Normal();                       // N(0, 1), Box–Muller
  double Normal(double mean, double stddev);
  bool Bernoulli(double p);
  Eigen::Vector3d UnitVector();  // uniform on the sphere

  // The full generator state, to save and restore a stream exactly: 4 state words, the cached
  // Normal spare and its flag.
  std::array<uint64_t, 6> State() const;
  void SetState(const std::array<uint64_t, 6>& state);

 private:
  uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0;
};

}  // namespace hairgan
