#include "sensor_model.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "gaussian_table.h"

namespace lightnav::render::detail {

SensorModel::SensorModel(const RenderOptions& options, int width)
    : options_(options), width_(width), normals_(static_cast<std::size_t>(width)), lost_(static_cast<std::size_t>(width)), millimetres_(static_cast<std::size_t>(width)) {
  const std::vector<double> q = normalQuantiles(256);
  std::uint8_t noise[256];
  for (int i = 0; i < 256; ++i) noise[i] = std::uint8_t(std::int8_t(std::lround(std::min(options.image_noise, 40.0) * q[i])));
  imageNoisePairs_.resize(65536);
  for (int i = 0; i < 65536; ++i) imageNoisePairs_[std::size_t(i)] = std::uint16_t(noise[i & 255] | (noise[i >> 8] << 8));
}

void SensorModel::depthRow(int r, const float* trueDepth, int height, Random rng, std::uint16_t* out) {
  const int W = width_;
  const float* row = trueDepth + std::size_t(r) * W;
  // lost[c] != 0: no depth at pixel c. 32-bit lanes throughout so that the loops vectorise.
  std::uint32_t* lost = lost_.data();
  if (!options_.edge_invalidation) {
    std::fill(lost, lost + W, 0u);
  } else {
    // A pixel is lost where the true depth jumps by more than edge_jump * z to a 4-neighbour. The
    // rows above and below stand in for themselves at the image border, the pixel itself for a
    // missing left or right neighbour; one pass, vectorised.
    const float jump = float(options_.edge_jump);
    const float* above = r > 0 ? row - W : row;
    const float* below = r + 1 < height ? row + W : row;
    auto jumps = [&](float z, float n) { return std::abs(z - n) > jump * z ? 1u : 0u; };
    lost[0] = jumps(row[0], above[0]) | jumps(row[0], below[0]) | (W > 1 ? jumps(row[0], row[1]) : 0u);
    for (int c = 1; c + 1 < W; ++c)
      lost[c] = jumps(row[c], above[c]) | jumps(row[c], below[c]) | jumps(row[c], row[c - 1]) | jumps(row[c], row[c + 1]);
    if (W > 1) lost[W - 1] = jumps(row[W - 1], above[W - 1]) | jumps(row[W - 1], below[W - 1]) | jumps(row[W - 1], row[W - 2]);
  }
  const float minDepth = float(options_.min_depth), maxDepth = float(options_.max_depth);
  // Every pixel draws its noise, valid or not, so a row's stream does not depend on the scene.
  const bool noisy = options_.noise && options_.depth_noise > 0;
  const float k = noisy ? float(options_.depth_noise) : 0.f;
  float* n = normals_.data();
  if (noisy) fillStandardNormals(rng, n, W);
  else std::fill(n, n + W, 0.f);
  std::int32_t* mm = millimetres_.data();
  for (int c = 0; c < W; ++c) {
    const float z = row[c] + k * row[c] * row[c] * n[c];
    const bool ok = (lost[c] == 0) & (z >= minDepth) & (z <= maxDepth);
    // max_depth <= 65.535 m keeps the rounded value inside uint16.
    mm[c] = ok ? std::int32_t(z * 1000.f + 0.5f) : 0;
  }
  for (int c = 0; c < W; ++c) out[c] = std::uint16_t(mm[c]);
}

void SensorModel::colourRow(const std::uint32_t* rgb, Random rng, std::uint8_t* out) {
  // Packed pixels to R, G, B bytes: a 4-byte store per pixel, each overwriting the byte past the
  // previous one; the last pixel is written byte by byte so nothing lands beyond the row.
  const int W = width_;
  for (int c = 0; c + 1 < W; ++c) std::memcpy(out + 3 * c, &rgb[c], 4);
  out[3 * (W - 1) + 0] = std::uint8_t(rgb[W - 1]);
  out[3 * (W - 1) + 1] = std::uint8_t(rgb[W - 1] >> 8);
  out[3 * (W - 1) + 2] = std::uint8_t(rgb[W - 1] >> 16);
  if (!(options_.noise && options_.image_noise > 0)) return;
  // Eight channels per random word: one byte picks each channel's noise, two bytes at a time.
  const int n = 3 * W;
  const std::uint16_t* pairs = imageNoisePairs_.data();
  auto noiseOf = [pairs](std::uint64_t bits) {  // eight int8 noise values, channel k in byte k
    return std::uint64_t(pairs[bits & 0xffff]) | (std::uint64_t(pairs[(bits >> 16) & 0xffff]) << 16) |
           (std::uint64_t(pairs[(bits >> 32) & 0xffff]) << 32) | (std::uint64_t(pairs[bits >> 48]) << 48);
  };
  int i = 0;
#if defined(__SSE2__)
  const __m128i zero = _mm_setzero_si128();
  for (; i + 8 <= n; i += 8) {
    const __m128i bytes = _mm_cvtsi64_si128(static_cast<long long>(noiseOf(rng.nextU64())));
    const __m128i noise = _mm_srai_epi16(_mm_unpacklo_epi8(bytes, bytes), 8);  // int8 -> int16
    __m128i* p = reinterpret_cast<__m128i*>(out + i);
    const __m128i values = _mm_add_epi16(_mm_unpacklo_epi8(_mm_loadl_epi64(p), zero), noise);
    _mm_storel_epi64(p, _mm_packus_epi16(values, values));  // saturates to [0, 255]
  }
#endif
  for (; i < n; i += 8) {
    const std::uint64_t noise = noiseOf(rng.nextU64());
    for (int k = i; k < std::min(n, i + 8); ++k)
      out[k] = std::uint8_t(std::clamp(int(out[k]) + int(std::int8_t(noise >> (8 * (k - i)))), 0, 255));
  }
}

}  // namespace lightnav::render::detail
