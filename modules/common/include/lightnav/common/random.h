#pragma once
// Seeded random numbers that give the same sequence on every platform and standard library
// (std::*_distribution does not promise that). Every random draw in lightnav comes from one of these,
// seeded from the scenario seed, so the same input and seed give the same bytes out.
#include <cstdint>

namespace lightnav {

class Random {
 public:
  explicit Random(std::uint64_t seed);
  std::uint64_t nextU64();                 // xoshiro256**
  double uniform();                        // [0, 1)
  double uniform(double lo, double hi);    // [lo, hi)
  double normal(double mean, double sigma);  // Box-Muller
  // A child stream for one consumer, independent of how many draws others make.
  Random split(std::uint64_t streamId) const;

 private:
  std::uint64_t s_[4];
  std::uint64_t seed_;
  bool hasSpare_ = false;
  double spare_ = 0;
};

}  // namespace lightnav
