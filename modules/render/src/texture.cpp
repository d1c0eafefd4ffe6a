#include "texture.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lightnav::render::detail {
namespace {
bool isPowerOfTwo(int v) { return v > 0 && (v & (v - 1)) == 0; }
}  // namespace

Texture::Texture(const RgbImage& image) {
  if (!isPowerOfTwo(image.width) || !isPowerOfTwo(image.height) ||
      image.data.size() != std::size_t(image.width) * image.height * 3)
    throw std::invalid_argument("Texture: image " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " is not a power-of-two RGB image");
  std::vector<int> widths, heights;
  std::size_t total = 0;
  for (int w = image.width, h = image.height;; w = std::max(1, w / 2), h = std::max(1, h / 2)) {
    Level l;
    l.widthMask = w - 1;
    l.heightMask = h - 1;
    l.widthShift = __builtin_ctz(unsigned(w));
    l.stride = std::uint32_t(w + 1);
    l.offset = total;
    levels_.push_back(l);
    widths.push_back(w);
    heights.push_back(h);
    total += std::size_t(w + 1) * h;
    if (w == 1 && h == 1) break;
  }
  texels_.resize(total);
  auto at = [&](std::size_t level, int x, int y) -> std::uint32_t& {
    return texels_[levels_[level].offset + std::size_t(y) * levels_[level].stride + std::size_t(x)];
  };
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = &image.data[3 * (std::size_t(y) * image.width + x)];
      at(0, x, y) = std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16);
    }
  // Each further level averages 2x2 texels of the previous one (1x2 or 2x1 once a side is 1),
  // rounding to nearest.
  for (std::size_t i = 1; i < levels_.size(); ++i) {
    const int fx = widths[i - 1] / widths[i], fy = heights[i - 1] / heights[i];
    const std::uint32_t n = std::uint32_t(fx * fy);
    for (int y = 0; y < heights[i]; ++y)
      for (int x = 0; x < widths[i]; ++x) {
        std::uint32_t sum[3] = {0, 0, 0};
        for (int dy = 0; dy < fy; ++dy)
          for (int dx = 0; dx < fx; ++dx) {
            const std::uint32_t t = at(i - 1, x * fx + dx, y * fy + dy);
            for (int ch = 0; ch < 3; ++ch) sum[ch] += (t >> (8 * ch)) & 255u;
          }
        std::uint32_t packed = 0;
        for (int ch = 0; ch < 3; ++ch) packed |= ((sum[ch] + n / 2) / n) << (8 * ch);
        at(i, x, y) = packed;
      }
  }
  // The wrap-around copy at the end of every row: texel (width, y) = texel (0, y).
  for (std::size_t i = 0; i < levels_.size(); ++i)
    for (int y = 0; y < heights[i]; ++y) at(i, widths[i], y) = at(i, 0, y);
}

}  // namespace lightnav::render::detail
