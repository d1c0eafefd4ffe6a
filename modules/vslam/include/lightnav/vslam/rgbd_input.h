#pragma once
// One RGB-D frame as the tracker takes it: an 8-bit grey image and a registered 16-bit depth image
// (value / RgbdCamera::depth_factor = z-depth in metres, 0 = no reading), both row-major and of the
// camera's size. An empty depth image means "no depth" (the frame is reported lost, not an error).
#include <cstdint>
#include <vector>

namespace lightnav::vslam {

struct RgbdInput {
  double timestamp = 0;               // (s) of the colour image
  double depth_time_offset = 0;       // (s) the depth image's time minus the colour image's
  int width = 0, height = 0;          // (px)
  std::vector<std::uint8_t> gray;     // width*height
  std::vector<std::uint16_t> depth;   // width*height, or empty
};

}  // namespace lightnav::vslam
