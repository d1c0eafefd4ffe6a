#pragma once
// Small colour copies of the camera's frames for the report's replay (recorded runs, `run --record`):
// one every kThumbnailPeriod of simulated time, shrunk to kThumbnailWidth pixels wide by averaging
// each block of pixels. A person watching the replay sees what the camera saw; the tracker never
// uses them.
#include <cstdint>
#include <vector>

namespace lightnav::render {
struct RgbdFrame;
}

namespace lightnav::rig {

struct CameraThumbnail {
  double t = 0;           // (s) the frame's capture time
  int width = 0;          // (px)
  int height = 0;         // (px)
  std::vector<std::uint8_t> rgb;  // width*height*3 bytes, row-major, R G B
};

constexpr double kThumbnailPeriod = 0.25;  // (s) four frames a second: about 1 MB a minute in the report
constexpr int kThumbnailWidth = 96;        // (px); the height keeps the frame's aspect ratio

// The frame's colour image shrunk to `width` pixels wide (never wider than the frame): every output
// pixel the mean of the input pixels whose centres fall in it.
CameraThumbnail makeThumbnail(const render::RgbdFrame& frame, int width = kThumbnailWidth);

// Appends the frame's thumbnail when it is the first frame at or after the next multiple of
// kThumbnailPeriod (and has a colour image).
void keepThumbnail(const render::RgbdFrame& frame, std::vector<CameraThumbnail>& kept);

}  // namespace lightnav::rig
