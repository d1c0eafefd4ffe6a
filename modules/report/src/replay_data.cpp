#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "lightnav/common/error.h"
#include "lightnav/common/json_writer.h"
#include "lightnav/common/period_bins.h"
#include "lightnav/report/html_report.h"
#include "lightnav/report/replay.h"

namespace lightnav::report {
namespace {

// A number to three decimals, trailing zeros dropped ("1.5", "-0.002", "3"), null when not finite:
// millimetres, milliseconds and milliradians are finer than the replay shows.
std::string milli(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

// Appends "a,b,c" (comma first unless `out` just opened an array).
void appendNumbers(std::string& out, std::initializer_list<double> values) {
  for (double v : values) {
    if (out.back() != '[') out += ',';
    out += milli(v);
  }
}

// The trajectory rows the replay shows: the first of each kReplayPeriod bin, and the last row.
std::vector<std::size_t> replayRows(const std::vector<nav::RunSample>& trajectory) {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < trajectory.size(); ++i)
    if (rows.empty() || periodBin(trajectory[i].t, kReplayPeriod) > periodBin(trajectory[rows.back()].t, kReplayPeriod))
      rows.push_back(i);
  if (!trajectory.empty() && rows.back() + 1 != trajectory.size()) rows.push_back(trajectory.size() - 1);
  return rows;
}

std::string obstacleJson(const world::Obstacle& o, const std::vector<double>& times) {
  std::string j = "{\"shape\":" + jsonQuote(world::toString(o.shape)) + ",\"mapped\":" + (o.mapped ? "true" : "false") +
                  ",\"size\":[";
  appendNumbers(j, {o.length, o.width});
  j += "],\"yaw\":" + milli(o.yaw) + ",\"at\":[";
  // A moving obstacle: its centre at every replay time (pairs); a static one: its centre once.
  if (o.isMoving())
    for (double t : times) {
      const Vec2 c = o.centerAt(t);
      appendNumbers(j, {c.x, c.y});
    }
  else
    appendNumbers(j, {o.center.x, o.center.y});
  j += "],\"path\":[";
  for (const Vec2& p : o.path) appendNumbers(j, {p.x, p.y});
  return j + "]}";
}

// The band of each replay time: the kept band of the same bin, or [] when there is none.
std::string bandsJson(const std::vector<rig::LocalPathSample>& bands, const std::vector<double>& times) {
  std::string j = "[";
  std::size_t k = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const long long bin = periodBin(times[i], kReplayPeriod);
    while (k < bands.size() && periodBin(bands[k].t, kReplayPeriod) < bin) ++k;
    j += i ? ",[" : "[";
    if (k < bands.size() && periodBin(bands[k].t, kReplayPeriod) == bin)
      for (const Vec2& p : bands[k].points) appendNumbers(j, {p.x, p.y});
    j += "]";
  }
  return j + "]";
}

// A thumbnail as a JPEG data URI (quality 80: a 96 x 72 frame is 2-3 kB).
std::string jpegDataUri(const rig::CameraThumbnail& th) {
  cv::Mat rgb(th.height, th.width, CV_8UC3, const_cast<std::uint8_t*>(th.rgb.data())), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<unsigned char> jpeg;
  if (!cv::imencode(".jpg", bgr, jpeg, {cv::IMWRITE_JPEG_QUALITY, 80})) throw Error("cannot encode a camera thumbnail as JPEG");
  return "data:image/jpeg;base64," + base64Encode(std::string(jpeg.begin(), jpeg.end()));
}

// The camera thumbnails: their times and JPEG data URIs (the replay shows the last one at or before
// its time).
std::string framesJson(const std::vector<rig::CameraThumbnail>& thumbnails) {
  std::string j = "{\"t\":[";
  for (const auto& th : thumbnails) appendNumbers(j, {th.t});
  j += "],\"image\":[";
  for (std::size_t i = 0; i < thumbnails.size(); ++i) j += (i ? "," : "") + jsonQuote(jpegDataUri(thumbnails[i]));
  return j + "]}";
}

}  // namespace

std::string replayJson(const world::Scenario& s, const rig::RunResult& r) {
  const std::vector<std::size_t> rows = replayRows(r.trajectory);
  std::vector<double> times;
  for (std::size_t i : rows) times.push_back(r.trajectory[i].t);

  std::string j = "{\"period\":" + milli(kReplayPeriod) + ",\"room\":[";
  appendNumbers(j, {s.room.minX(), s.room.minY(), s.room.maxX(), s.room.maxY()});
  j += "],\"car\":[";
  appendNumbers(j, {s.car.length, s.car.width});
  j += "],\"start\":[";
  appendNumbers(j, {r.problem.start.x, r.problem.start.y});
  j += "],\"goal\":[";
  appendNumbers(j, {r.problem.goal.x, r.problem.goal.y});
  j += "],\"obstacles\":[";
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) j += (i ? "," : "") + obstacleJson(s.obstacles[i], times);
  j += "],\"plan\":[";
  for (const auto& p : r.plan.trajectory) appendNumbers(j, {p.pose.x, p.pose.y});
  j += "],\"t\":[";
  for (double t : times) appendNumbers(j, {t});
  j += "],\"truth\":[";
  for (std::size_t i : rows) appendNumbers(j, {r.trajectory[i].pose.x, r.trajectory[i].pose.y, r.trajectory[i].pose.theta});
  if (r.localization == "vslam") {
    // Rows without an estimate (a collision's last row) hold nulls: the replay draws no estimate there.
    j += "],\"estimate\":[";
    const double none = std::nan("");
    for (std::size_t i : rows) {
      const nav::RunSample& row = r.trajectory[i];
      if (row.has_estimate) appendNumbers(j, {row.estimate.x, row.estimate.y, row.estimate.theta});
      else appendNumbers(j, {none, none, none});
    }
  }
  j += "]";
  if (!r.local_paths.empty()) j += ",\"band\":" + bandsJson(r.local_paths, times);
  if (!r.thumbnails.empty()) j += ",\"frames\":" + framesJson(r.thumbnails);
  return j + "}";
}

}  // namespace lightnav::report
