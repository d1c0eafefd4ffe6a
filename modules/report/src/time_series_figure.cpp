#include "lightnav/report/time_series_figure.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lightnav/common/error.h"
#include "lightnav/common/geometry.h"

namespace lightnav::report {
namespace {

// Figure geometry (pixels).
constexpr int kWidth = 1000, kTitleH = 36, kLeft = 80, kRight = 30;
constexpr int kHeaderH = 22, kPlotH = 130, kGapH = 14, kBottomH = 44;
const std::vector<std::string> kPanelLabels = {"min h (sq. m)", "omega (rad/s)", "x (m)", "y (m)", "theta (rad, unwrapped)"};

constexpr auto kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kInk(30, 30, 30), kAxisInk(90, 90, 90), kGridInk(230, 230, 230), kZeroInk(120, 120, 120);

cv::Scalar bgr(Rgb c) { return cv::Scalar(c.b, c.g, c.r); }

struct Series {
  std::string label;
  std::vector<double> values;  // one per sample; NaN leaves a gap
  cv::Scalar colour;
  bool dashed = false;
};

struct Panel {
  std::string label;
  std::vector<Series> series;
  bool zero_line = false;  // min h: the safety boundary h = 0, always inside the y range
};

// An axis range with "nice" ticks (1, 2 or 5 times a power of ten).
struct Axis {
  double lo = 0, hi = 1;
  std::vector<double> ticks;
  int decimals = 0;
};

Axis niceAxis(double lo, double hi, int maxTicks) {
  Axis a;
  a.lo = lo;
  a.hi = hi;
  const double raw = (hi - lo) / maxTicks;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * mag;
  for (double m : {1.0, 2.0, 5.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (long long k = (long long)std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; ++k) a.ticks.push_back(double(k) * step);
  a.decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
  return a;
}

// The y range of a panel: its finite values (and 0 for the h panel), padded by 5 %.
Axis valueAxis(const Panel& p) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : p.series)
    for (double v : s.values)
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  if (p.zero_line) {
    lo = std::min(lo, 0.0);
    hi = std::max(hi, 0.0);
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
  const double pad = 0.05 * (hi - lo);
  return niceAxis(lo - pad, hi + pad, 5);
}

Axis timeAxis(const std::vector<nav::RunSample>& samples) {
  double lo = 0, hi = 1;
  if (!samples.empty()) {
    lo = std::min(0.0, samples.front().t);
    hi = std::max(samples.back().t, lo + 1e-3);
  }
  return niceAxis(lo, hi, 10);
}

std::string tickLabel(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::vector<Panel> buildPanels(const std::vector<nav::RunSample>& samples) {
  const double nan = std::nan("");
  const auto trueColour = bgr(kTrueSeriesColour), estColour = bgr(kEstimateSeriesColour);
  Panel h{kPanelLabels[0], {{"min_i h_i (SRP circles)", {}, bgr(kMinHSeriesColour), false}}, true};
  Panel omega{kPanelLabels[1], {{"omega (command)", {}, trueColour, false}}, false};
  Panel x{kPanelLabels[2], {{"true", {}, trueColour, false}}, false};
  Panel y{kPanelLabels[3], {{"true", {}, trueColour, false}}, false};
  Panel th{kPanelLabels[4], {{"true", {}, trueColour, false}}, false};
  std::vector<double> ex, ey, eth;
  bool anyEstimate = false;
  double unwrapped = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    unwrapped = i == 0 ? s.pose.theta : unwrapped + wrapToPi(s.pose.theta - samples[i - 1].pose.theta);
    h.series[0].values.push_back(s.min_h);
    omega.series[0].values.push_back(s.omega);
    x.series[0].values.push_back(s.pose.x);
    y.series[0].values.push_back(s.pose.y);
    th.series[0].values.push_back(unwrapped);
    anyEstimate |= s.has_estimate;
    ex.push_back(s.has_estimate ? s.estimate.x : nan);
    ey.push_back(s.has_estimate ? s.estimate.y : nan);
    // The estimate's heading on the same branch as the true one, so the two curves compare.
    eth.push_back(s.has_estimate ? unwrapped + wrapToPi(s.estimate.theta - s.pose.theta) : nan);
  }
  if (anyEstimate) {
    x.series.push_back({"estimate (vslam)", ex, estColour, true});
    y.series.push_back({"estimate (vslam)", ey, estColour, true});
    th.series.push_back({"estimate (vslam)", eth, estColour, true});
  }
  return {h, omega, x, y, th};
}

// A polyline, dashed by arc length (8 px on, 5 px off) so dashes look the same at any sample rate.
void drawLine(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& colour, bool dashed) {
  constexpr double kOn = 8, kPeriod = 13;
  double arc = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const cv::Point2d a = pts[i - 1], b = pts[i];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (!dashed) {
      cv::line(img, a, b, colour, 2, cv::LINE_AA);
      continue;
    }
    double done = 0;
    while (done < len) {
      const double phase = std::fmod(arc, kPeriod);
      const double piece = std::min(len - done, phase < kOn ? kOn - phase : kPeriod - phase);
      if (phase < kOn) {
        const cv::Point2d p = a + (b - a) * (done / len), q = a + (b - a) * ((done + piece) / len);
        cv::line(img, p, q, colour, 2, cv::LINE_AA);
      }
      done += piece;
      arc += piece;
    }
  }
}

// A series as pixel polylines, split at its gaps (non-finite values).
void drawSeries(cv::Mat& img, const PixelRect& r, const Series& s, const std::vector<nav::RunSample>& samples, const Axis& t,
                const Axis& v) {
  std::vector<cv::Point2d> run;
  auto flush = [&] {
    drawLine(img, run, s.colour, s.dashed);
    run.clear();
  };
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!std::isfinite(s.values[i])) {
      flush();
      continue;
    }
    run.emplace_back(r.x + (samples[i].t - t.lo) / (t.hi - t.lo) * r.width, r.y + r.height - (s.values[i] - v.lo) / (v.hi - v.lo) * r.height);
  }
  flush();
}

void drawLegend(cv::Mat& img, const PixelRect& r, const Panel& p) {
  struct Entry {
    std::string label;
    cv::Scalar colour;
    bool dashed;
  };
  std::vector<Entry> entries;
  for (const auto& s : p.series) entries.push_back({s.label, s.colour, s.dashed});
  if (p.zero_line) entries.push_back({"h = 0 (safety boundary)", kZeroInk, true});
  int x = r.x + r.width;  // right-aligned, last entry rightmost
  const int y = r.y - 8;
  for (auto e = entries.rbegin(); e != entries.rend(); ++e) {
    int base = 0;
    const cv::Size size = cv::getTextSize(e->label, kFont, 0.42, 1, &base);
    x -= size.width;
    cv::putText(img, e->label, {x, y + 4}, kFont, 0.42, kInk, 1, cv::LINE_AA);
    x -= 36;
    drawLine(img, {{double(x), double(y)}, {double(x + 28), double(y)}}, e->colour, e->dashed);
    x -= 20;
  }
}

void drawPanel(cv::Mat& img, const PixelRect& r, const Panel& p, const std::vector<nav::RunSample>& samples, const Axis& t,
               bool timeLabels) {
  const Axis v = valueAxis(p);
  auto px = [&](double tt) { return int(std::lround(r.x + (tt - t.lo) / (t.hi - t.lo) * r.width)); };
  auto py = [&](double vv) { return int(std::lround(r.y + r.height - (vv - v.lo) / (v.hi - v.lo) * r.height)); };
  for (double tt : t.ticks) {
    cv::line(img, {px(tt), r.y}, {px(tt), r.y + r.height}, kGridInk, 1);
    cv::line(img, {px(tt), r.y + r.height}, {px(tt), r.y + r.height + 4}, kAxisInk, 1);
    if (timeLabels) {
      const std::string s = tickLabel(tt, t.decimals);
      int base = 0;
      const int w = cv::getTextSize(s, kFont, 0.4, 1, &base).width;
      cv::putText(img, s, {px(tt) - w / 2, r.y + r.height + 18}, kFont, 0.4, kAxisInk, 1, cv::LINE_AA);
    }
  }
  for (double vv : v.ticks) {
    cv::line(img, {r.x, py(vv)}, {r.x + r.width, py(vv)}, kGridInk, 1);
    cv::line(img, {r.x - 4, py(vv)}, {r.x, py(vv)}, kAxisInk, 1);
    const std::string s = tickLabel(vv, v.decimals);
    int base = 0;
    const int w = cv::getTextSize(s, kFont, 0.4, 1, &base).width;
    cv::putText(img, s, {r.x - 8 - w, py(vv) + 4}, kFont, 0.4, kAxisInk, 1, cv::LINE_AA);
  }
  if (p.zero_line) drawLine(img, {{double(r.x), double(py(0))}, {double(r.x + r.width), double(py(0))}}, kZeroInk, true);
  for (const auto& s : p.series) drawSeries(img, r, s, samples, t, v);
  cv::rectangle(img, {r.x, r.y}, {r.x + r.width, r.y + r.height}, kAxisInk, 1);
  cv::putText(img, p.label, {r.x, r.y - 6}, kFont, 0.5, kInk, 1, cv::LINE_AA);
  drawLegend(img, r, p);
  if (samples.empty()) cv::putText(img, "no samples", {r.x + r.width / 2 - 45, r.y + r.height / 2}, kFont, 0.5, kAxisInk, 1, cv::LINE_AA);
}

}  // namespace

TimeSeriesLayout timeSeriesLayout() {
  TimeSeriesLayout l;
  l.width = kWidth;
  l.panels = kPanelLabels;
  int y = kTitleH;
  for (std::size_t i = 0; i < kPanelLabels.size(); ++i) {
    y += kHeaderH;
    l.plots.push_back({kLeft, y, kWidth - kLeft - kRight, kPlotH});
    y += kPlotH + kGapH;
  }
  l.height = y + kBottomH;
  return l;
}

std::string timeSeriesPng(const std::vector<nav::RunSample>& samples, const std::string& title) {
  const TimeSeriesLayout layout = timeSeriesLayout();
  cv::Mat img(layout.height, layout.width, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(img, title, {kLeft, 24}, kFont, 0.6, kInk, 1, cv::LINE_AA);
  const Axis t = timeAxis(samples);
  const auto panels = buildPanels(samples);
  for (std::size_t i = 0; i < panels.size(); ++i) drawPanel(img, layout.plots[i], panels[i], samples, t, i + 1 == panels.size());
  const PixelRect& last = layout.plots.back();
  cv::putText(img, "t (s)", {last.x + last.width / 2 - 16, last.y + last.height + 38}, kFont, 0.5, kInk, 1, cv::LINE_AA);
  std::vector<unsigned char> buf;
  if (!cv::imencode(".png", img, buf)) throw Error("cannot encode timeseries.png");
  return std::string(buf.begin(), buf.end());
}

}  // namespace lightnav::report
