#include "lightnav/report/top_view.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "lightnav/common/error.h"

namespace lightnav::report {
namespace {
cv::Scalar bgr(Rgb c) { return cv::Scalar(c.b, c.g, c.r); }
}  // namespace

struct TopView::Impl {
  cv::Mat img;
  double scale;
  double minX, maxY;
  int margin = 40, titleH = 30, legendW = 290;
  bool legendShown = true;
  struct LegendEntry {
    std::string label;
    Rgb colour;
    bool dashed;
  };
  std::vector<LegendEntry> legend;

  cv::Point px(const Vec2& p) const {
    return {int(std::lround(margin + (p.x - minX) * scale)), int(std::lround(titleH + margin + (maxY - p.y) * scale))};
  }
  void drawLegend(cv::Mat& out) const;
  void addLegend(const std::string& label, Rgb c, bool dashed) {
    if (!label.empty()) legend.push_back({label, c, dashed});
  }
};

TopView::TopView(const world::Scenario& s, double px_per_m) : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.scale = px_per_m;
  im.minX = s.room.minX();
  im.maxY = s.room.maxY();
  const int w = int(std::lround(s.room.size_x * px_per_m)) + 2 * im.margin + im.legendW;
  const int h = int(std::lround(s.room.size_y * px_per_m)) + 2 * im.margin + im.titleH;
  im.img = cv::Mat(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  // Floor with a 1 m grid, then the walls.
  const cv::Point tl = im.px({s.room.minX(), s.room.maxY()}), br = im.px({s.room.maxX(), s.room.minY()});
  cv::rectangle(im.img, tl, br, cv::Scalar(248, 248, 248), cv::FILLED);
  for (double x = std::ceil(s.room.minX()); x <= s.room.maxX(); x += 1.0)
    cv::line(im.img, im.px({x, s.room.minY()}), im.px({x, s.room.maxY()}), cv::Scalar(228, 228, 228), 1);
  for (double y = std::ceil(s.room.minY()); y <= s.room.maxY(); y += 1.0)
    cv::line(im.img, im.px({s.room.minX(), y}), im.px({s.room.maxX(), y}), cv::Scalar(228, 228, 228), 1);
  cv::rectangle(im.img, tl, br, cv::Scalar(40, 40, 40), 3);
  // Axis labels every 2 m.
  for (double x = std::ceil(s.room.minX()); x <= s.room.maxX(); x += 2.0) {
    const cv::Point p = im.px({x, s.room.minY()});
    cv::putText(im.img, std::to_string(int(x)), {p.x - 6, p.y + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(90, 90, 90), 1, cv::LINE_AA);
  }
  for (double y = std::ceil(s.room.minY()); y <= s.room.maxY(); y += 2.0) {
    const cv::Point p = im.px({s.room.minX(), y});
    cv::putText(im.img, std::to_string(int(y)), {p.x - 28, p.y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(90, 90, 90), 1, cv::LINE_AA);
  }
}

TopView::~TopView() = default;
TopView::TopView(TopView&&) noexcept = default;

void TopView::drawObstacles(const world::Scenario& s, double t) {
  Impl& im = *impl_;
  for (const auto& o : s.obstacles) {
    const cv::Scalar fill = o.mapped ? cv::Scalar(150, 150, 150) : cv::Scalar(120, 160, 230);
    if (o.shape == world::ObstacleShape::Cylinder) {
      cv::circle(im.img, im.px(o.centerAt(t)), int(std::lround(o.length / 2 * im.scale)), fill, cv::FILLED, cv::LINE_AA);
      continue;
    }
    std::vector<cv::Point> poly;
    for (const auto& c : o.footprintAt(t).corners()) poly.push_back(im.px(c));
    cv::fillConvexPoly(im.img, poly, fill, cv::LINE_AA);
    cv::polylines(im.img, poly, true, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
    if (o.shape == world::ObstacleShape::Table) {  // a table top: draw its diagonals ("hollow")
      cv::line(im.img, poly[0], poly[2], cv::Scalar(200, 200, 200), 1, cv::LINE_AA);
      cv::line(im.img, poly[1], poly[3], cv::Scalar(200, 200, 200), 1, cv::LINE_AA);
    }
    if (!o.path.empty()) {
      for (std::size_t i = 1; i < o.path.size(); ++i)
        cv::line(im.img, im.px(o.path[i - 1]), im.px(o.path[i]), fill, 1, cv::LINE_AA);
    }
  }
  im.addLegend("obstacle (mapped)", {150, 150, 150}, false);
  bool anyUnmapped = false;
  for (const auto& o : s.obstacles) anyUnmapped |= !o.mapped;
  if (anyUnmapped) im.addLegend("obstacle (not in map)", {230, 160, 120}, false);
}

void TopView::drawCircles(const std::vector<Circle>& circles, Rgb colour, const std::string& label) {
  Impl& im = *impl_;
  for (const auto& c : circles)
    cv::circle(im.img, im.px(c.center), int(std::lround(c.radius * im.scale)), bgr(colour), 1, cv::LINE_AA);
  im.addLegend(label, colour, false);
}

void TopView::drawPath(const std::vector<Vec2>& path, Rgb colour, int thickness, const std::string& label, bool dashed) {
  Impl& im = *impl_;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (dashed && (i / 4) % 2 == 1) continue;
    cv::line(im.img, im.px(path[i - 1]), im.px(path[i]), bgr(colour), thickness, cv::LINE_AA);
  }
  im.addLegend(label, colour, dashed);
}

void TopView::drawCar(const Pose2& pose, double length, double width, Rgb colour) {
  Impl& im = *impl_;
  std::vector<cv::Point> poly;
  for (const auto& c : OrientedRect{pose.position(), length, width, pose.theta}.corners()) poly.push_back(im.px(c));
  cv::polylines(im.img, poly, true, bgr(colour), 2, cv::LINE_AA);
  const Vec2 nose = pose.position() + Vec2{std::cos(pose.theta), std::sin(pose.theta)} * (length * 0.8);
  cv::arrowedLine(im.img, im.px(pose.position()), im.px(nose), bgr(colour), 2, cv::LINE_AA, 0, 0.3);
}

void TopView::drawMarker(const Vec2& p, Rgb colour, const std::string& label) {
  Impl& im = *impl_;
  const cv::Point c = im.px(p);
  cv::drawMarker(im.img, c, bgr(colour), cv::MARKER_TILTED_CROSS, 14, 3, cv::LINE_AA);
  cv::putText(im.img, label, {c.x + 10, c.y + 22}, cv::FONT_HERSHEY_SIMPLEX, 0.5, bgr(colour), 1, cv::LINE_AA);
}

void TopView::showLegend(bool show) {
  Impl& im = *impl_;
  if (show == im.legendShown) return;
  const int w = im.img.cols + (show ? im.legendW : -im.legendW);
  im.img = im.img(cv::Rect(0, 0, std::min(w, im.img.cols), im.img.rows)).clone();
  if (show) cv::copyMakeBorder(im.img, im.img, 0, 0, 0, im.legendW, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
  im.legendShown = show;
}

void TopView::drawTitle(const std::string& title) {
  Impl& im = *impl_;
  cv::putText(im.img, title, {im.margin, 26}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
}

std::string TopView::encodePng() const {
  const Impl& im = *impl_;
  cv::Mat out = im.img.clone();
  if (im.legendShown) im.drawLegend(out);
  std::vector<unsigned char> buf;
  if (!cv::imencode(".png", out, buf)) throw Error("cannot encode PNG");
  return std::string(buf.begin(), buf.end());
}

void TopView::Impl::drawLegend(cv::Mat& out) const {
  const Impl& im = *this;
  // Legend to the right of the room.
  const int x0 = out.cols - im.legendW + 10;
  int y = im.titleH + im.margin + 10;
  for (const auto& e : im.legend) {
    if (e.dashed) {
      cv::line(out, {x0, y}, {x0 + 10, y}, bgr(e.colour), 3, cv::LINE_AA);
      cv::line(out, {x0 + 18, y}, {x0 + 28, y}, bgr(e.colour), 3, cv::LINE_AA);
    } else {
      cv::line(out, {x0, y}, {x0 + 28, y}, bgr(e.colour), 3, cv::LINE_AA);
    }
    cv::putText(out, e.label, {x0 + 36, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
    y += 22;
  }
  // Scale bar: 1 m.
  const int sy = out.rows - 14;
  cv::line(out, {x0, sy}, {x0 + int(im.scale), sy}, cv::Scalar(0, 0, 0), 2);
  cv::putText(out, "1 m", {x0 + int(im.scale) + 6, sy + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

}  // namespace lightnav::report
