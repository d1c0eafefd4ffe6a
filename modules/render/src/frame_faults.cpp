#include "lightnav/render/frame_faults.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "lightnav/common/random.h"

namespace lightnav::render {
namespace {

// Random streams per fault kind, split again per frame index.
constexpr std::uint64_t kDropStream = 0xF0D1, kHoleStream = 0xF0D2;

// Zeroes round blobs of depth (centres uniform over the image) until `fraction` of the pixels is
// covered by them.
void punchDepthHoles(double fraction, double radius_px, Random rng, RgbdFrame& f) {
  const int w = f.width(), h = f.height();
  const std::size_t target = std::size_t(fraction * double(w) * double(h));
  std::vector<std::uint8_t> covered(std::size_t(w) * h, 0);
  std::size_t count = 0;
  while (count < target) {
    const double cx = rng.uniform(0, w), cy = rng.uniform(0, h), r = radius_px * rng.uniform(0.5, 1.5);
    const int c0 = std::max(0, int(std::floor(cx - r))), c1 = std::min(w - 1, int(std::ceil(cx + r)));
    const int r0 = std::max(0, int(std::floor(cy - r))), r1 = std::min(h - 1, int(std::ceil(cy + r)));
    for (int y = r0; y <= r1 && count < target; ++y)
      for (int x = c0; x <= c1 && count < target; ++x) {
        const std::size_t i = std::size_t(y) * w + x;
        if (covered[i] || (x - cx) * (x - cx) + (y - cy) * (y - cy) > r * r) continue;
        covered[i] = 1;
        f.depth_mm[i] = 0;
        ++count;
      }
  }
}

}  // namespace

bool applyFrameFaults(const world::FaultSpec& faults, std::uint64_t seed, RgbdFrame& frame) {
  const double t = frame.timestamp;
  if (faults.drop_window && faults.drop_window->contains(t)) return false;
  if (faults.drop_probability > 0 && Random(seed).split(kDropStream).split(frame.index).uniform() < faults.drop_probability)
    return false;
  if (faults.depth_hole_fraction > 0 && t >= faults.depth_holes_from)
    punchDepthHoles(faults.depth_hole_fraction, faults.depth_hole_radius_px,
                    Random(seed).split(kHoleStream).split(frame.index), frame);
  cv::Mat rgb(frame.height(), frame.width(), CV_8UC3, frame.rgb.data());
  // A camera turning (the car's only fast motion) smears along image rows.
  if (faults.blur_length_px > 1 && faults.blur_window.contains(t))
    cv::blur(rgb, rgb, cv::Size(faults.blur_length_px, 1), cv::Point(-1, -1), cv::BORDER_REPLICATE);
  if ((faults.light_gain != 1 || faults.light_offset != 0) && t >= faults.light_from)
    rgb.convertTo(rgb, -1, faults.light_gain, faults.light_offset);  // saturates to 0..255
  return true;
}

}  // namespace lightnav::render
