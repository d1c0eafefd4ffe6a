#include "lightnav/render/frame_images.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"

namespace lightnav::render {
namespace {

void writePng(const cv::Mat& image, const std::string& path) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) throw Error(path + ": cannot encode PNG");
  writeFileAtomically(path, std::string(bytes.begin(), bytes.end()));
}

void checkFrame(const RgbdFrame& f, const std::string& path) {
  const std::size_t n = std::size_t(f.width()) * f.height();
  if (n == 0 || f.depth_mm.size() != n) throw Error(path + ": frame has no depth image to save");
}

}  // namespace

void saveRgbPng(const RgbdFrame& frame, const std::string& path) {
  if (frame.rgb.size() != std::size_t(frame.width()) * frame.height() * 3 || frame.rgb.empty())
    throw Error(path + ": frame has no colour image to save");
  const cv::Mat rgb(frame.height(), frame.width(), CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  writePng(bgr, path);
}

void saveDepthColourPng(const RgbdFrame& frame, const std::string& path, double maxDepth) {
  checkFrame(frame, path);
  cv::Mat grey(frame.height(), frame.width(), CV_8UC1);
  const double scale = 255.0 / (maxDepth * 1000.0);
  for (int r = 0; r < frame.height(); ++r)
    for (int c = 0; c < frame.width(); ++c)
      grey.at<uchar>(r, c) = cv::saturate_cast<uchar>(frame.depthAt(c, r) * scale);
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_VIRIDIS);
  for (int r = 0; r < frame.height(); ++r)
    for (int c = 0; c < frame.width(); ++c)
      if (frame.depthAt(c, r) == 0) colour.at<cv::Vec3b>(r, c) = cv::Vec3b(0, 0, 0);
  writePng(colour, path);
}

void saveDepthTumPng(const RgbdFrame& frame, const std::string& path) {
  checkFrame(frame, path);
  cv::Mat depth(frame.height(), frame.width(), CV_16UC1);
  for (int r = 0; r < frame.height(); ++r)
    for (int c = 0; c < frame.width(); ++c)
      depth.at<std::uint16_t>(r, c) = std::uint16_t(std::min<std::uint32_t>(65535u, std::uint32_t(frame.depthAt(c, r)) * 5u));
  writePng(depth, path);
}

}  // namespace lightnav::render
