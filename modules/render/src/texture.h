#pragma once
// A mip-mapped RGBA8 texture with power-of-two sides, sampled bilinearly with wrap-around. The
// sampler is inline: it runs once per pixel in the shading loop and dominates the renderer's cost,
// so it works in fixed point: 7-bit sub-texel weights, channels in 16-bit SIMD lanes, and each texel
// row stored with a copy of its first texel at the end so that the two texels of a row that a
// bilinear sample blends are adjacent (one 64-bit load per row).
#include <algorithm>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace lightnav::render::detail {

// An RGB image, 3 bytes per texel, row-major (what the decoration painters produce).
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> data;
};

class Texture {
 public:
  Texture() = default;
  // Builds the texture and its mip chain (2x2 box filter down to 1x1). The image's sides must be
  // powers of two (throws std::invalid_argument otherwise).
  explicit Texture(const RgbImage& image);

  int width() const { return levels_.empty() ? 0 : levels_[0].widthMask + 1; }
  int height() const { return levels_.empty() ? 0 : levels_[0].heightMask + 1; }
  int levelCount() const { return int(levels_.size()); }

  // Bilinear sample of mip level `level` (clamped to the chain) at level-0 texel coordinates given
  // in fixed point with 7 fractional bits (u128 = u * 128, v128 = v * 128), times `shade` (256 = 1,
  // at most 256): packed R | G << 8 | B << 16. Texel (i, j) of level 0 covers [i, i+1) x [j, j+1);
  // coordinates wrap around.
  //
  // `sharpness16` / 16 >= 1 steepens the blend between texels (weights pushed away from 1/2 by
  // that factor, clamped): with the magnification as sharpness, a texture seen from very close
  // keeps edges one pixel wide instead of smearing each over many pixels; 16 is plain bilinear.
  std::uint32_t sampleShaded(int u128, int v128, int level, int sharpness16, std::uint32_t shade) const {
    return sampleLevel(u128, v128, level < 0 ? 0 : std::min(level, maxLevel()), sharpness16, shade);
  }
  int maxLevel() const { return int(levels_.size()) - 1; }

#if defined(__SSE2__)
  // Four samples of one level at once (as four sampleLevel calls): the addressing and the weights
  // in SIMD, then the blends pixel by pixel. Coordinates and sharpness as four int32 lanes.
  void sample4Level(__m128i u128, __m128i v128, int level, __m128i sharpness16, std::uint32_t shade,
                    std::uint32_t* out) const {
    const Level& L = levels_[std::size_t(level)];
    const __m128i shift = _mm_cvtsi32_si128(level), half = _mm_set1_epi32(64), fraction = _mm_set1_epi32(127);
    const __m128i X = _mm_sub_epi32(_mm_sra_epi32(u128, shift), half);
    const __m128i Y = _mm_sub_epi32(_mm_sra_epi32(v128, shift), half);
    const __m128i x0 = _mm_and_si128(_mm_srai_epi32(X, 7), _mm_set1_epi32(L.widthMask));
    const __m128i yi = _mm_srai_epi32(Y, 7), heightMask = _mm_set1_epi32(L.heightMask);
    const __m128i y0 = _mm_and_si128(yi, heightMask);
    const __m128i y1 = _mm_and_si128(_mm_add_epi32(yi, _mm_set1_epi32(1)), heightMask);
    // Row start y * (width + 1) = (y << widthShift) + y.
    const __m128i widthShift = _mm_cvtsi32_si128(L.widthShift), base = _mm_add_epi32(x0, _mm_set1_epi32(int(L.offset)));
    alignas(16) std::int32_t index0[4], index1[4], wx2[4], wy2[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(index0), _mm_add_epi32(base, _mm_add_epi32(_mm_sll_epi32(y0, widthShift), y0)));
    _mm_store_si128(reinterpret_cast<__m128i*>(index1), _mm_add_epi32(base, _mm_add_epi32(_mm_sll_epi32(y1, widthShift), y1)));
    // Weights, steepened: clamp(64 + ((w - 64) * sharpness16 >> 4), 0, 127); madd multiplies the
    // low 16 bits of each lane (the high halves of sharpness16 are 0).
    auto weight = [&](__m128i coordinate) {
      const __m128i centred = _mm_sub_epi32(_mm_and_si128(coordinate, fraction), half);
      __m128i w = _mm_add_epi32(_mm_srai_epi32(_mm_madd_epi16(centred, sharpness16), 4), half);
      w = _mm_andnot_si128(_mm_cmplt_epi32(w, _mm_setzero_si128()), w);
      const __m128i over = _mm_cmpgt_epi32(w, fraction);
      w = _mm_or_si128(_mm_and_si128(over, fraction), _mm_andnot_si128(over, w));
      return _mm_or_si128(w, _mm_slli_epi32(w, 16));  // two 16-bit copies, ready to broadcast
    };
    _mm_store_si128(reinterpret_cast<__m128i*>(wx2), weight(X));
    _mm_store_si128(reinterpret_cast<__m128i*>(wy2), weight(Y));
    const __m128i zero = _mm_setzero_si128();
    const __m128i shade8 = _mm_shuffle_epi32(_mm_cvtsi32_si128(int(shade * 0x10001u)), 0);
    const std::uint32_t* t = texels_.data();
    // Two pixels at a time: each one's rows blended vertically in its own register (texels x0 and
    // x0 + 1 side by side), then both pixels' horizontal blend, shading and packing together.
    for (int k = 0; k < 4; k += 2) {
      auto vertical = [&](int j, __m128i wy8) {
        const __m128i top = _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(t + index0[j])), zero);
        const __m128i bottom = _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(t + index1[j])), zero);
        return _mm_add_epi16(top, _mm_srai_epi16(_mm_mullo_epi16(_mm_sub_epi16(bottom, top), wy8), 7));
      };
      const __m128i wy = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(&wy2[k]));
      const __m128i a = vertical(k, _mm_shuffle_epi32(wy, _MM_SHUFFLE(0, 0, 0, 0)));
      const __m128i b = vertical(k + 1, _mm_shuffle_epi32(wy, _MM_SHUFFLE(1, 1, 1, 1)));
      const __m128i left = _mm_unpacklo_epi64(a, b), right = _mm_unpackhi_epi64(a, b);
      const __m128i wx = _mm_shuffle_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(&wx2[k])), _MM_SHUFFLE(1, 1, 0, 0));
      __m128i h = _mm_add_epi16(left, _mm_srai_epi16(_mm_mullo_epi16(_mm_sub_epi16(right, left), wx), 7));
      h = _mm_srli_epi16(_mm_mullo_epi16(h, shade8), 8);
      _mm_storel_epi64(reinterpret_cast<__m128i*>(out + k), _mm_packus_epi16(h, h));
    }
  }
#endif
  // sampleShaded for a level already in [0, maxLevel()].
  std::uint32_t sampleLevel(int u128, int v128, int level, int sharpness16, std::uint32_t shade) const {
    const Level& L = levels_[std::size_t(level)];
    // This level's fixed-point coordinates (arithmetic shifts: floor), minus half a texel so that
    // texel centres blend.
    const int X = (u128 >> level) - 64, Y = (v128 >> level) - 64;
    const int x0 = (X >> 7) & L.widthMask;
    const int y0 = (Y >> 7) & L.heightMask, y1 = ((Y >> 7) + 1) & L.heightMask;
    const std::uint32_t* row0 = texels_.data() + L.offset + std::size_t(y0) * L.stride + x0;
    const std::uint32_t* row1 = texels_.data() + L.offset + std::size_t(y1) * L.stride + x0;
    int wx = X & 127, wy = Y & 127;
    if (sharpness16 != 16) {  // magnified: steepen the blend
      wx = std::clamp(64 + (((wx - 64) * sharpness16) >> 4), 0, 127);
      wy = std::clamp(64 + (((wy - 64) * sharpness16) >> 4), 0, 127);
    }
#if defined(__SSE2__)
    // Channels of texels (x0, x0 + 1) of both rows as 16-bit lanes; differences times 7-bit weights
    // fit in signed 16 bits. A weight times 0x10001 broadcasts with one shuffle.
    const __m128i zero = _mm_setzero_si128();
    const __m128i top = _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(row0)), zero);
    const __m128i bottom = _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(row1)), zero);
    const __m128i wy8 = _mm_shuffle_epi32(_mm_cvtsi32_si128(wy * 0x10001), 0);
    const __m128i wx8 = _mm_shuffle_epi32(_mm_cvtsi32_si128(wx * 0x10001), 0);
    const __m128i shade8 = _mm_shuffle_epi32(_mm_cvtsi32_si128(int(shade * 0x10001u)), 0);
    __m128i h = _mm_add_epi16(top, _mm_srai_epi16(_mm_mullo_epi16(_mm_sub_epi16(bottom, top), wy8), 7));
    h = _mm_add_epi16(h, _mm_srai_epi16(_mm_mullo_epi16(_mm_sub_epi16(_mm_srli_si128(h, 8), h), wx8), 7));
    h = _mm_srli_epi16(_mm_mullo_epi16(h, shade8), 8);
    return std::uint32_t(_mm_cvtsi128_si32(_mm_packus_epi16(h, h)));
#else
    std::uint32_t out = 0;
    for (int s = 0; s < 24; s += 8) {
      const int a = int((row0[0] >> s) & 255u), b = int((row0[1] >> s) & 255u);
      const int c = int((row1[0] >> s) & 255u), d = int((row1[1] >> s) & 255u);
      const int left = a + (((c - a) * wy) >> 7), right = b + (((d - b) * wy) >> 7);
      const int v = left + (((right - left) * wx) >> 7);
      out |= ((std::uint32_t(v) * shade) >> 8) << s;
    }
    return out;
#endif
  }

 private:
  struct Level {
    int widthMask = 0, heightMask = 0;  // width - 1, height - 1
    int widthShift = 0;                 // log2(width)
    std::uint32_t stride = 0;           // texels per stored row: width + 1
    std::size_t offset = 0;             // first texel in texels_
  };
  std::vector<Level> levels_;
  std::vector<std::uint32_t> texels_;  // R | G << 8 | B << 16, all levels one after the other
};

// The sharpness (times 16) for a pixel footprint of f level-0 texels, given f^2: the magnification
// 1/f when magnifying (f < 1), capped at 64, else 1.
inline int sharpness16ForSquared(float footprintSquared) {
  if (!(footprintSquared < 1.f)) return 16;
  const float magnification = 1.f / std::sqrt(std::max(footprintSquared, 1.f / 4096.f));
  return int(16.f * magnification);
}

// The mip level whose texels best match a pixel footprint of f level-0 texels, given f^2:
// round(log2 f) = floor(log2(2 f^2) / 2), read from the float's exponent (no libm call); 0 when
// magnifying.
inline int mipLevelForSquared(float footprintSquared) {
  const float twice = 2.f * footprintSquared;
  if (!(twice >= 4.f)) return 0;
  std::uint32_t bits;
  static_assert(sizeof(bits) == sizeof(twice));
  std::memcpy(&bits, &twice, sizeof(bits));
  return (int((bits >> 23) & 255u) - 127) >> 1;
}

}  // namespace lightnav::render::detail
