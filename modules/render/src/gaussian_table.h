#pragma once
// Fast standard-normal draws for the per-pixel sensor noise: 4096 quantiles of N(0, 1), picked by
// 12-bit fields of lightnav::Random's 64-bit output. A Box-Muller draw per pixel and channel
// (log, sqrt, sin, cos) would cost more than rendering the pixel; a quantile table is exact in
// distribution up to its 4096 levels (tails to +-3.7 sigma) and costs a load.
#include <array>
#include <cstdint>
#include <vector>

#include "lightnav/common/random.h"

namespace lightnav::render::detail {

// The `count` quantiles of N(0, 1) at probabilities (i + 0.5) / count, rescaled to unit variance
// (the cut-off tails would leave it a little under 1).
std::vector<double> normalQuantiles(int count);

class GaussianTable {
 public:
  static constexpr int kBits = 12;
  static constexpr int kSize = 1 << kBits;
  static const GaussianTable& instance();
  // The standard-normal quantile picked by the low 12 bits of `bits`.
  float operator()(std::uint64_t bits) const { return q_[bits & (kSize - 1)]; }

 private:
  GaussianTable();
  std::array<float, kSize> q_;
};

// Fills out[0..n) with standard-normal draws from `rng`, five per 64-bit output.
inline void fillStandardNormals(Random& rng, float* out, int n) {
  const GaussianTable& table = GaussianTable::instance();
  constexpr int perDraw = 64 / GaussianTable::kBits;
  int i = 0;
  for (; i + perDraw <= n; i += perDraw) {
    std::uint64_t bits = rng.nextU64();
    for (int k = 0; k < perDraw; ++k, bits >>= GaussianTable::kBits) out[i + k] = table(bits);
  }
  if (i < n) {
    std::uint64_t bits = rng.nextU64();
    for (; i < n; ++i, bits >>= GaussianTable::kBits) out[i] = table(bits);
  }
}

}  // namespace lightnav::render::detail
