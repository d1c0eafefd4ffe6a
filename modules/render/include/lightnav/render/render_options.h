#pragma once
// Options of the synthetic RGB-D sensor: depth range, depth noise, invalidation at depth
// discontinuities and image noise. Defaults model an Intel RealSense D435i. They are read from the
// scenario's [render] section (keys, units and defaults: docs/rendering.md).
#include "lightnav/common/config.h"

namespace lightnav::render {

struct RenderOptions {
  // Master switch for the random parts of the sensor model (depth noise and image noise). With it
  // off, depth is the exact z-depth rounded to the millimetre and colour is the exact shading.
  bool noise = true;
  double min_depth = 0.2;    // (m) nearer surfaces give no depth (0): the D435i's minimum range
  double max_depth = 10.0;   // (m) farther surfaces give no depth (0): the D435i's useful range
  // (1/m) structured-light depth noise: sigma_z = depth_noise * z^2, z in metres. 0.0015 is a
  // D435i with about 0.035 px subpixel disparity error (f = 466 px, baseline 50 mm).
  double depth_noise = 0.0015;
  // Pixels whose true depth differs from a 4-neighbour's by more than edge_jump * z give no depth,
  // as a stereo sensor loses the pixels along occlusion edges.
  bool edge_invalidation = true;
  double edge_jump = 0.05;  // (fraction of the pixel's depth)
  double image_noise = 2.0;  // (grey levels of 255, at most 40) sigma of Gaussian noise added to each colour channel
  // Threads that render a frame, each a band of rows (1: the calling thread only; 0: one per
  // hardware thread, the default: the simulated loop waits for each frame). The frame is
  // byte-identical whatever the count.
  int threads = 0;

  // Options with every random part and every invalidation switched off except the range limits:
  // depth is the exact z-depth, rounded to the millimetre (for tests and ground-truth renders).
  static RenderOptions exact();

  // Reads the keys above (all optional: noise, min_depth, max_depth, depth_noise, edge_invalidation,
  // edge_jump, image_noise, threads) from `section`, validates them and rejects unknown keys in it.
  // Throws lightnav::Error "FILE: [render] key: ... (expected ...)".
  static RenderOptions loadFrom(ConfigSection& section);
  // loadFrom(config.section("render")); the section may be absent (then all defaults apply).
  static RenderOptions fromConfig(const Config& config);
};

}  // namespace lightnav::render
