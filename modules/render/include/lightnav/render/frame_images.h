#pragma once
// PNG images of a frame: the colour image, a colour-mapped depth image for people, and the 16-bit
// depth image of the TUM RGB-D format (5000 units per metre, 0 = invalid). Files are written to a
// temporary name and renamed when complete; failures throw lightnav::Error naming the path.
#include <string>

#include "lightnav/render/rgbd_frame.h"

namespace lightnav::render {

void saveRgbPng(const RgbdFrame& frame, const std::string& path);

// Depth mapped through a perceptual colour map (near: dark blue ... far: yellow) over
// [0, maxDepth] metres; invalid pixels are black.
void saveDepthColourPng(const RgbdFrame& frame, const std::string& path, double maxDepth);

// 16-bit grey PNG, value = depth in metres * 5000 (TUM RGB-D convention), saturating at 65535.
void saveDepthTumPng(const RgbdFrame& frame, const std::string& path);

}  // namespace lightnav::render
