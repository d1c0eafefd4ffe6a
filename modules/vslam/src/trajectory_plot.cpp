// The top-view figure of `lightnav track`: estimate vs ground truth (OpenCV drawing, PNG bytes).
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lightnav/common/error.h"
#include "lightnav/vslam/trajectory.h"

namespace lightnav::vslam {

std::string trajectoryPlotPng(const std::vector<StampedPose>& estimate, const std::vector<StampedPose>& truth,
                              const Eigen::Isometry3d& alignment, const std::string& title) {
  // 2D points: truth frame x-y with ground truth, else the estimate's x-z (camera z forward).
  const bool withTruth = !truth.empty();
  std::vector<cv::Point2d> est, gt;
  for (const auto& p : estimate) {
    const Eigen::Vector3d q = withTruth ? Eigen::Vector3d(alignment * p.T_wc.translation()) : p.T_wc.translation();
    est.emplace_back(withTruth ? q.x() : q.x(), withTruth ? q.y() : q.z());
  }
  if (withTruth) {
    // Only the part of the ground truth the estimate covers (plus a little), so the scale suits.
    const double t0 = estimate.empty() ? -1e300 : estimate.front().t - 0.05;
    const double t1 = estimate.empty() ? 1e300 : estimate.back().t + 0.05;
    for (const auto& p : truth)
      if (p.t >= t0 && p.t <= t1) gt.emplace_back(p.T_wc.translation().x(), p.T_wc.translation().y());
  }
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto* v : {&est, &gt})
    for (const auto& p : *v) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  if (x0 > x1) x0 = y0 = -0.5, x1 = y1 = 0.5;
  const double span = std::max({x1 - x0, y1 - y0, 0.05}) * 1.15;
  const double cxw = 0.5 * (x0 + x1), cyw = 0.5 * (y0 + y1);
  const int W = 800, H = 860, plot = 740, left = 30, top = 90;
  const double s = plot / span;
  auto toPx = [&](const cv::Point2d& p) {
    return cv::Point(int(std::lround(left + plot / 2.0 + (p.x - cxw) * s)), int(std::lround(top + plot / 2.0 - (p.y - cyw) * s)));
  };
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  // Grid at a round spacing.
  const double raw = span / 8, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / mag < 2 ? 2 * mag : raw / mag < 5 ? 5 * mag : 10 * mag;
  for (double g = std::floor((cxw - span / 2) / step) * step; g <= cxw + span / 2; g += step) {
    const int px = toPx({g, 0}).x;
    if (px >= left && px <= left + plot) cv::line(img, {px, top}, {px, top + plot}, cv::Scalar(230, 230, 230), 1);
  }
  for (double g = std::floor((cyw - span / 2) / step) * step; g <= cyw + span / 2; g += step) {
    const int py = toPx({0, g}).y;
    if (py >= top && py <= top + plot) cv::line(img, {left, py}, {left + plot, py}, cv::Scalar(230, 230, 230), 1);
  }
  cv::rectangle(img, {left, top}, {left + plot, top + plot}, cv::Scalar(120, 120, 120), 1);
  const cv::Scalar gtColour(150, 150, 150), estColour(200, 90, 20);  // BGR: grey, blue
  auto polyline = [&](const std::vector<cv::Point2d>& v, const cv::Scalar& c, int thick) {
    for (std::size_t k = 1; k < v.size(); ++k) cv::line(img, toPx(v[k - 1]), toPx(v[k]), c, thick, cv::LINE_AA);
    if (!v.empty()) cv::circle(img, toPx(v.front()), 5, c, 2, cv::LINE_AA);
  };
  polyline(gt, cv::Scalar(160, 160, 160), 5);  // wide and light, so the estimate on top leaves it visible
  polyline(est, estColour, 2);
  cv::putText(img, title, {left, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  int ly = 58;
  if (withTruth) {
    cv::line(img, {left, ly}, {left + 30, ly}, gtColour, 2);
    cv::putText(img, "ground truth (x-y)", {left + 38, ly + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.5, gtColour, 1, cv::LINE_AA);
  }
  cv::line(img, {left + 260, ly}, {left + 290, ly}, estColour, 2);
  cv::putText(img, withTruth ? "estimate, aligned (Horn)" : "estimate (x-z of the first camera)", {left + 298, ly + 5},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, estColour, 1, cv::LINE_AA);
  char buf[64];
  std::snprintf(buf, sizeof buf, "grid %g m; circles: start", step);
  cv::putText(img, buf, {left, top + plot + 25}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", img, png)) throw Error("trajectory figure: PNG encoding failed");
  return std::string(png.begin(), png.end());
}

}  // namespace lightnav::vslam
