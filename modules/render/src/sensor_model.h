#pragma once
// The sensor model between the exact render and the frame: for depth, invalidation at depth
// discontinuities (decided on the true depth), structured-light noise with sigma = k z^2, the range
// limits and rounding to millimetres; for colour, Gaussian image noise and rounding to 8 bits.
// Each row draws from its own random stream, so rows can be processed in any order. The loops are
// plain array passes that the compiler vectorises. Depth noise draws 4096-level normal quantiles;
// image noise, which ends up rounded to whole grey levels, 256-level ones (8 per random word).
#include <cstdint>
#include <vector>

#include "lightnav/common/random.h"
#include "lightnav/render/render_options.h"

namespace lightnav::render::detail {

class SensorModel {
 public:
  SensorModel(const RenderOptions& options, int width);
  // Row r of the depth image (mm, 0 = invalid) from the true z-depth image (m, width x height).
  void depthRow(int r, const float* trueDepth, int height, Random rng, std::uint16_t* out);
  // One row of colour (packed R | G << 8 | B << 16 per pixel) to R, G, B bytes.
  void colourRow(const std::uint32_t* rgb, Random rng, std::uint8_t* out);

 private:
  RenderOptions options_;
  int width_;
  std::vector<float> normals_;       // one row's depth noise draws
  std::vector<std::uint32_t> lost_;  // one row: non-zero where a pixel gives no depth
  std::vector<std::int32_t> millimetres_;  // one row's depth before narrowing to uint16
  // Image noise in whole grey levels for two channels at once, indexed by 16 random bits: entry i
  // holds round(image_noise * q) (int8) for the 256 quantiles q of N(0, 1) picked by the low and the
  // high byte of i. Colour values are whole levels, so adding the rounded noise gives exactly
  // round(value + noise), at one table load per two channels. image_noise <= 40 keeps it in int8.
  std::vector<std::uint16_t> imageNoisePairs_;
};

}  // namespace lightnav::render::detail
