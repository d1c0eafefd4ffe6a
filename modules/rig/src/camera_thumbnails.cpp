#include "lightnav/rig/camera_thumbnails.h"

#include <algorithm>
#include <utility>

#include "lightnav/common/period_bins.h"
#include "lightnav/render/rgbd_frame.h"

namespace lightnav::rig {

CameraThumbnail makeThumbnail(const render::RgbdFrame& frame, int width) {
  CameraThumbnail th;
  th.t = frame.timestamp;
  // A frame without a whole colour image (none rendered, or damaged) has no thumbnail (width 0).
  if (frame.width() <= 0 || frame.height() <= 0 || frame.rgb.size() != std::size_t(frame.width()) * frame.height() * 3)
    return th;
  th.width = std::clamp(width, 1, frame.width());
  th.height = std::max(1, (frame.height() * th.width + frame.width() / 2) / frame.width());
  // Sums per output pixel: input column c lands in output column c * width / frame width.
  std::vector<std::uint32_t> sum(std::size_t(th.width) * th.height * 3, 0), count(std::size_t(th.width) * th.height, 0);
  for (int r = 0; r < frame.height(); ++r) {
    const int orow = int(std::int64_t(r) * th.height / frame.height());
    for (int c = 0; c < frame.width(); ++c) {
      const std::size_t o = std::size_t(orow) * th.width + std::size_t(std::int64_t(c) * th.width / frame.width());
      const std::uint8_t* p = frame.rgbAt(c, r);
      for (int k = 0; k < 3; ++k) sum[o * 3 + k] += p[k];
      ++count[o];
    }
  }
  th.rgb.resize(sum.size());
  for (std::size_t o = 0; o < count.size(); ++o)
    for (int k = 0; k < 3; ++k) th.rgb[o * 3 + k] = std::uint8_t((sum[o * 3 + k] + count[o] / 2) / count[o]);
  return th;
}

void keepThumbnail(const render::RgbdFrame& frame, std::vector<CameraThumbnail>& kept) {
  if (startsNewPeriod(frame.timestamp, kept, kThumbnailPeriod))
    if (CameraThumbnail th = makeThumbnail(frame); th.width > 0) kept.push_back(std::move(th));
}

}  // namespace lightnav::rig
