// timeseries.png: the layout (five stacked panels on one time axis), each series drawn in its own
// panel, values mapped the right way up, theta unwrapped, the estimate only with vslam, gaps for
// non-finite values, and the same bytes for the same samples.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>

#include "lightnav/common/geometry.h"
#include "lightnav/report/time_series_figure.h"

using namespace lightnav;
using namespace lightnav::report;

namespace {

// A drive of 20 s at 10 Hz: x and y rise linearly, theta turns steadily through +-pi (so the wrapped
// angle jumps once), min h is positive, omega constant.
std::vector<nav::RunSample> drive(bool withEstimate) {
  std::vector<nav::RunSample> samples;
  for (int i = 0; i <= 200; ++i) {
    nav::RunSample s;
    s.t = 0.1 * i;
    s.pose = Pose2{-4 + 0.2 * s.t, -4 + 0.3 * s.t, wrapToPi(2.5 + 0.05 * s.t)};
    s.omega = 0.05;
    s.v = 0.4;
    s.min_h = 0.3 + 0.01 * s.t;
    if (withEstimate && i >= 20) {  // like a relocalised run: no estimate for the first 2 s
      s.has_estimate = true;
      s.estimate = Pose2{s.pose.x + 0.3, s.pose.y - 0.3, wrapToPi(s.pose.theta + 0.2)};
    }
    samples.push_back(s);
  }
  return samples;
}

cv::Mat decode(const std::string& png) {
  return cv::imdecode(std::vector<unsigned char>(png.begin(), png.end()), cv::IMREAD_COLOR);
}

bool is(const cv::Vec3b& px, Rgb c) { return px[0] == c.b && px[1] == c.g && px[2] == c.r; }

// Pixels of exactly `c` inside a panel's plot area.
int pixelsOf(const cv::Mat& img, const PixelRect& r, Rgb c) {
  int n = 0;
  for (int y = r.y + 1; y < r.y + r.height; ++y)
    for (int x = r.x + 1; x < r.x + r.width; ++x) n += is(img.at<cv::Vec3b>(y, x), c) ? 1 : 0;
  return n;
}

// The mean row of the pixels of `c` in columns [x0, x1) of a plot area (-1 when there are none).
double meanRow(const cv::Mat& img, const PixelRect& r, Rgb c, int x0, int x1) {
  double sum = 0;
  int n = 0;
  for (int y = r.y + 1; y < r.y + r.height; ++y)
    for (int x = x0; x < x1; ++x)
      if (is(img.at<cv::Vec3b>(y, x), c)) sum += y, ++n;
  return n ? sum / n : -1;
}

// The largest vertical extent of `c` in any one column: a wrapped angle's jump draws a vertical line.
int tallestColumn(const cv::Mat& img, const PixelRect& r, Rgb c) {
  int best = 0;
  for (int x = r.x + 1; x < r.x + r.width; ++x) {
    int top = -1, bottom = -1;
    for (int y = r.y + 1; y < r.y + r.height; ++y)
      if (is(img.at<cv::Vec3b>(y, x), c)) {
        if (top < 0) top = y;
        bottom = y;
      }
    if (top >= 0) best = std::max(best, bottom - top);
  }
  return best;
}

enum Panel { kMinH, kOmega, kX, kY, kTheta };

}  // namespace

TEST(TimeSeriesLayout, FivePanelsStackedOnOneTimeAxis) {
  const TimeSeriesLayout l = timeSeriesLayout();
  ASSERT_EQ(l.plots.size(), 5u);
  ASSERT_EQ(l.panels.size(), 5u);
  EXPECT_EQ(l.panels[kMinH].rfind("min h", 0), 0u);
  EXPECT_EQ(l.panels[kOmega].rfind("omega", 0), 0u);
  EXPECT_EQ(l.panels[kTheta].rfind("theta", 0), 0u);
  for (std::size_t i = 0; i < l.plots.size(); ++i) {
    const PixelRect& r = l.plots[i];
    EXPECT_EQ(r.x, l.plots[0].x);  // same t axis: same left edge and width
    EXPECT_EQ(r.width, l.plots[0].width);
    EXPECT_GT(r.height, 60);
    EXPECT_LE(r.x + r.width, l.width);
    EXPECT_LE(r.y + r.height, l.height);
    if (i > 0) {
      EXPECT_GT(r.y, l.plots[i - 1].y + l.plots[i - 1].height);  // stacked, not overlapping
    }
  }
}

TEST(TimeSeriesPng, DrawsEachSeriesInItsPanel) {
  const std::string png = timeSeriesPng(drive(false), "paper_room t1");
  const cv::Mat img = decode(png);
  const TimeSeriesLayout l = timeSeriesLayout();
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, l.width);
  EXPECT_EQ(img.rows, l.height);
  // min h in its colour, only in its panel; the true-pose series in every other panel.
  EXPECT_GT(pixelsOf(img, l.plots[kMinH], kMinHSeriesColour), 300);
  for (int p : {kOmega, kX, kY, kTheta}) {
    EXPECT_GT(pixelsOf(img, l.plots[p], kTrueSeriesColour), 300) << l.panels[p];
    EXPECT_EQ(pixelsOf(img, l.plots[p], kMinHSeriesColour), 0) << l.panels[p];
  }
  EXPECT_EQ(pixelsOf(img, l.plots[kMinH], kTrueSeriesColour), 0);
  // No estimate without vslam.
  for (int p : {kX, kY, kTheta}) EXPECT_EQ(pixelsOf(img, l.plots[p], kEstimateSeriesColour), 0) << l.panels[p];
  // Rising values rise on the page: the right end of x (and y) is higher (smaller row) than the left.
  for (int p : {kX, kY}) {
    const PixelRect& r = l.plots[p];
    const double left = meanRow(img, r, kTrueSeriesColour, r.x + 2, r.x + 40);
    const double right = meanRow(img, r, kTrueSeriesColour, r.x + r.width - 40, r.x + r.width - 2);
    ASSERT_GT(left, 0);
    ASSERT_GT(right, 0);
    EXPECT_GT(left - right, r.height / 2.0) << l.panels[p];
  }
  // theta is unwrapped: its curve has no vertical jump through the panel where the angle crosses pi.
  EXPECT_LT(tallestColumn(img, l.plots[kTheta], kTrueSeriesColour), l.plots[kTheta].height / 4);
}

TEST(TimeSeriesPng, AddsTheEstimateWithVslamOnlyWhereItExists) {
  const cv::Mat img = decode(timeSeriesPng(drive(true), "vslam"));
  const TimeSeriesLayout l = timeSeriesLayout();
  for (int p : {kX, kY, kTheta}) {
    const PixelRect& r = l.plots[p];
    EXPECT_GT(pixelsOf(img, r, kEstimateSeriesColour), 150) << l.panels[p];
    // No estimate during the first 2 s (of 20): the leftmost 5 % of the plot has none.
    EXPECT_LT(meanRow(img, r, kEstimateSeriesColour, r.x + 2, r.x + r.width / 20), 0) << l.panels[p];
  }
  for (int p : {kMinH, kOmega}) EXPECT_EQ(pixelsOf(img, l.plots[p], kEstimateSeriesColour), 0) << l.panels[p];
}

TEST(TimeSeriesPng, SameSamplesSameBytesAndDifferentSamplesDifferentPixels) {
  EXPECT_EQ(timeSeriesPng(drive(true), "t"), timeSeriesPng(drive(true), "t"));
  auto other = drive(false);
  for (auto& s : other) s.omega = -0.5 + 0.05 * s.t;
  EXPECT_NE(timeSeriesPng(other, "t"), timeSeriesPng(drive(false), "t"));
}

TEST(TimeSeriesPng, NonFiniteValuesAndEmptyRunsStillGiveAFigure) {
  auto samples = drive(false);
  for (std::size_t i = 50; i < 120; ++i) samples[i].min_h = INFINITY;  // no circles for a while
  const TimeSeriesLayout l = timeSeriesLayout();
  const cv::Mat gap = decode(timeSeriesPng(samples, "gap"));
  ASSERT_FALSE(gap.empty());
  const PixelRect& h = l.plots[kMinH];
  // The gap (t in [5, 12) s of [0, 20]) is empty in the min h panel; both sides are drawn.
  EXPECT_LT(meanRow(gap, h, kMinHSeriesColour, h.x + h.width * 30 / 100, h.x + h.width * 55 / 100), 0);
  EXPECT_GT(meanRow(gap, h, kMinHSeriesColour, h.x + 2, h.x + h.width / 5), 0);
  EXPECT_GT(meanRow(gap, h, kMinHSeriesColour, h.x + h.width * 7 / 10, h.x + h.width - 2), 0);

  const cv::Mat empty = decode(timeSeriesPng({}, "empty"));
  ASSERT_FALSE(empty.empty());
  EXPECT_EQ(empty.cols, l.width);
  EXPECT_EQ(pixelsOf(empty, l.plots[kX], kTrueSeriesColour), 0);
}
