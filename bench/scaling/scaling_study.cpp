// The scaling study of docs/RESULTS.md: plan time per metre of path in generated rooms of growing
// size at constant density, for every registered planner; prints a Markdown table and writes a
// log-log figure.
//   build/bench/scaling/scaling_study [--rooms N] [--png docs/images/scaling.png]
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/world/room_generator.h"

using namespace lightnav;

namespace {

const int kSizes[] = {9, 36, 144, 576};

struct Point {
  double tables, ms_per_m;
  int reached, rooms;
};

double medianPlanMs(planning::GlobalPlanner& p, const planning::PlanningProblem& pr, double& metres, bool& reached) {
  std::vector<double> t;
  for (int k = 0; k < 3; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = p.plan(pr);
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    metres = r.pathLength();
    reached = r.reached();
  }
  std::sort(t.begin(), t.end());
  return t[1];
}

void drawFigure(const std::map<std::string, std::vector<Point>>& series, const std::string& path) {
  const int W = 720, H = 480, L = 80, R = 160, T = 40, B = 60;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  double ymin = INFINITY, ymax = 0;
  for (const auto& [name, pts] : series)
    for (const auto& p : pts) {
      ymin = std::min(ymin, p.ms_per_m);
      ymax = std::max(ymax, p.ms_per_m);
    }
  const double ly0 = std::floor(std::log10(ymin)), ly1 = std::ceil(std::log10(ymax));
  const double lx0 = std::log10(5.0), lx1 = std::log10(1000.0);
  auto px = [&](double tables, double v) {
    return cv::Point(int(L + (std::log10(tables) - lx0) / (lx1 - lx0) * (W - L - R)),
                     int(H - B - (std::log10(v) - ly0) / (ly1 - ly0) * (H - T - B)));
  };
  cv::rectangle(img, {L, T}, {W - R, H - B}, cv::Scalar(0, 0, 0), 1);
  for (double e = ly0; e <= ly1; e += 1) {
    const cv::Point p = px(5.0, std::pow(10, e));
    cv::line(img, {L, p.y}, {W - R, p.y}, cv::Scalar(220, 220, 220), 1);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", std::pow(10, e));
    cv::putText(img, buf, {8, p.y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  for (int k : kSizes) {
    const cv::Point p = px(k, std::pow(10, ly0));
    cv::line(img, {p.x, T}, {p.x, H - B}, cv::Scalar(220, 220, 220), 1);
    cv::putText(img, std::to_string(k), {p.x - 10, H - B + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::putText(img, "tables in the room (constant density, log)", {L + 80, H - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "plan time per metre of path (ms/m, log)", {L, T - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  const cv::Scalar colours[] = {cv::Scalar(40, 40, 200), cv::Scalar(200, 90, 40), cv::Scalar(40, 160, 40), cv::Scalar(150, 40, 150)};
  int c = 0, ly = T + 20;
  for (const auto& [name, pts] : series) {
    const cv::Scalar col = colours[c++ % 4];
    for (std::size_t i = 0; i < pts.size(); ++i) {
      cv::circle(img, px(pts[i].tables, pts[i].ms_per_m), 5, col, cv::FILLED, cv::LINE_AA);
      if (i) cv::line(img, px(pts[i - 1].tables, pts[i - 1].ms_per_m), px(pts[i].tables, pts[i].ms_per_m), col, 2, cv::LINE_AA);
    }
    cv::line(img, {W - R + 15, ly}, {W - R + 45, ly}, col, 3);
    cv::putText(img, name, {W - R + 52, ly + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    ly += 24;
  }
  cv::imwrite(path, img);
}

}  // namespace

int main(int argc, char** argv) {
  int rooms = 5;
  std::string png;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--rooms")) rooms = std::max(1, std::atoi(argv[i + 1]));
    if (!std::strcmp(argv[i], "--png")) png = argv[i + 1];
  }
  std::map<std::string, std::vector<Point>> series;
  std::printf("| planner | tables | room side (m) | reached | path (m, total) | plan time (ms, total of medians) | ms per m |\n|---|---|---|---|---|---|---|\n");
  for (const auto& name : planning::plannerNames()) {
    auto planner = planning::makePlanner(name, Config());
    for (int k : kSizes) {
      world::RoomGeneratorOptions o;
      o.tables = k;
      double ms = 0, metres = 0, side = 0;
      int reached = 0;
      for (int i = 0; i < rooms; ++i) {
        const auto s = world::generateRandomRoom(o, 2026, i);
        side = s.room.size_x;
        double m = 0;
        bool ok = false;
        ms += medianPlanMs(*planner, planning::problemFromScenario(s, s.targets[0]), m, ok);
        metres += m;
        reached += ok ? 1 : 0;
      }
      series[name].push_back({double(k), ms / metres, reached, rooms});
      std::printf("| %s | %d | %.0f | %d/%d | %.1f | %.2f | %.4f |\n", name.c_str(), k, side, reached, rooms, metres, ms, ms / metres);
      std::fflush(stdout);
    }
  }
  if (!png.empty()) drawFigure(series, png);
  return 0;
}
