#pragma once
// Helpers of the mapping tests: the paper room's mapping drive (poses along a route through the
// outer corridor and every aisle), ground-truth rasterisation of the tables' footprints, and an
// independent reader of map_server's grid.yaml + grid.pgm (written here, not shared with the module).
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/mapping/occupancy_grid.h"
#include "lightnav/world/scenario.h"

namespace lightnav::mapping::test {

inline std::string paperRoomPath() { return std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini"; }

// Car poses every `step` metres along the waypoints, turning in place in `turnStep` steps at corners.
inline std::vector<Pose2> routePoses(const std::vector<Vec2>& waypoints, double step, double turnStep) {
  std::vector<Pose2> poses;
  double heading = std::atan2(waypoints[1].y - waypoints[0].y, waypoints[1].x - waypoints[0].x);
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    const Vec2 a = waypoints[i], b = waypoints[i + 1];
    const double target = std::atan2(b.y - a.y, b.x - a.x);
    const double turn = wrapToPi(target - heading);
    const int turns = int(std::ceil(std::abs(turn) / turnStep));
    for (int k = 1; k <= turns; ++k) poses.push_back({a.x, a.y, wrapToPi(heading + turn * k / turns)});
    heading = target;
    const double len = (b - a).norm();
    for (double s = 0; s < len; s += step) {
      const Vec2 p = a + (b - a) * (s / len);
      poses.push_back({p.x, p.y, heading});
    }
  }
  return poses;
}

// The paper room's drive: a loop along the outer corridor, then both vertical and both horizontal
// aisles, so every face of every table is seen from 1 to 4 m.
inline std::vector<Vec2> paperRoomRoute() {
  const double c = 4.25, a = 1.5;
  return {{-c, -c}, {c, -c}, {c, c}, {-c, c}, {-c, -c}, {-a, -c}, {-a, c}, {a, c},
          {a, -c},  {c, -c}, {c, -a}, {-c, -a}, {-c, a}, {c, a}};
}

// Cells whose centre lies in a mapped obstacle's footprint, over the cells `inRoom` accepts.
inline std::vector<char> truthOccupancy(const OccupancyGrid& g, const world::Scenario& s) {
  std::vector<char> truth(g.cellCount(), 0);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
      for (const world::Obstacle& o : s.obstacles)
        if (rectContains(o.footprintAt(0), g.cellCenter(cx, cy))) truth[g.index(cx, cy)] = 1;
  return truth;
}

// An independent map_server reader: YAML "key: value" lines and a P5 PGM, parsed with streams.
struct MapServerMap {
  std::map<std::string, std::string> yaml;
  int width = 0, height = 0, maxval = 0;
  std::vector<std::uint8_t> pixels;  // rows from the top of the image
  double resolution = 0, origin_x = 0, origin_y = 0, occupied_thresh = 0, free_thresh = 0;
  bool negate = false;

  // map_server's trinary interpretation of the pixel under cell (cx, cy): 0 free, 100 occupied, -1 unknown.
  int value(int cx, int cy) const {
    const double v = pixels[std::size_t(height - 1 - cy) * std::size_t(width) + std::size_t(cx)];
    const double p = negate ? v / maxval : (maxval - v) / maxval;
    return p > occupied_thresh ? 100 : p < free_thresh ? 0 : -1;
  }
};

inline MapServerMap readMapServer(const std::string& dir) {
  MapServerMap m;
  std::ifstream y(dir + "/grid.yaml");
  if (!y) throw std::runtime_error("no grid.yaml");
  for (std::string line; std::getline(y, line);) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string value = line.substr(colon + 1);
    value.erase(0, value.find_first_not_of(' '));
    m.yaml[line.substr(0, colon)] = value;
  }
  m.resolution = std::stod(m.yaml.at("resolution"));
  std::string origin = m.yaml.at("origin");
  for (char& ch : origin)
    if (ch == '[' || ch == ']' || ch == ',') ch = ' ';
  std::istringstream os(origin);
  double yaw = 1;
  os >> m.origin_x >> m.origin_y >> yaw;
  if (!os || yaw != 0) throw std::runtime_error("bad origin");
  m.negate = m.yaml.at("negate") == "1";
  m.occupied_thresh = std::stod(m.yaml.at("occupied_thresh"));
  m.free_thresh = std::stod(m.yaml.at("free_thresh"));

  std::ifstream p(dir + "/" + m.yaml.at("image"), std::ios::binary);
  std::string magic;
  p >> magic;
  if (magic != "P5") throw std::runtime_error("not P5");
  const auto skipComments = [&] {
    p >> std::ws;
    while (p.peek() == '#') {
      std::string comment;
      std::getline(p, comment);
      p >> std::ws;
    }
  };
  skipComments();
  p >> m.width;
  skipComments();
  p >> m.height;
  skipComments();
  p >> m.maxval;
  p.get();  // the one whitespace byte before the pixels
  m.pixels.resize(std::size_t(m.width) * std::size_t(m.height));
  p.read(reinterpret_cast<char*>(m.pixels.data()), std::streamsize(m.pixels.size()));
  if (!p || p.peek() != EOF) throw std::runtime_error("bad PGM size");
  return m;
}

}  // namespace lightnav::mapping::test
