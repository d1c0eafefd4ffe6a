#pragma once
// A top-view figure of a room (PNG): walls, true obstacle footprints, the planner's SRP circles,
// planned and driven paths, start and target, with a legend and a metre scale. OpenCV stays in the
// .cpp; the figure is built with this small API and encoded to PNG bytes.
#include <memory>
#include <string>
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/world/scenario.h"

namespace lightnav::report {

struct Rgb {
  unsigned char r, g, b;
};

class TopView {
 public:
  // A canvas for the room of `scenario` at `px_per_m` pixels per metre.
  explicit TopView(const world::Scenario& scenario, double px_per_m = 80);
  ~TopView();
  TopView(TopView&&) noexcept;

  void drawObstacles(const world::Scenario& scenario, double t = 0);  // footprints, tables hatched
  void drawCircles(const std::vector<Circle>& circles, Rgb colour, const std::string& label);
  void drawPath(const std::vector<Vec2>& path, Rgb colour, int thickness, const std::string& label, bool dashed = false);
  void drawCar(const Pose2& pose, double length, double width, Rgb colour);
  void drawMarker(const Vec2& p, Rgb colour, const std::string& label);
  void drawTitle(const std::string& title);
  void showLegend(bool show);  // on by default; off drops the legend column (for panel grids)
  std::string encodePng() const;  // the finished figure, legend included

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightnav::report
