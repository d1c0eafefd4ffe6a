// The paper room mapped from rendered RGB-D frames at true camera poses: occupied cells against the
// tables' true footprints, the nine extracted rectangles against the truth, the saved files read back
// by an independent reader, the costmap figure. Measured figures are printed (docs/mapping.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/text.h"
#include "lightnav/mapping/costmap_image.h"
#include "lightnav/mapping/grid_files.h"
#include "lightnav/mapping/mapping_options.h"
#include "lightnav/render/renderer.h"
#include "lightnav/world/scenario_loader.h"
#include "mapping_test_support.h"

namespace lightnav::mapping {
namespace {

const Vec2 kPoseOffset{0.30, -0.20};  // a second grid is built with every camera pose moved by this

struct PaperRoomMap {
  world::Scenario scenario;
  MappingOptions options;
  MapExtent room;
  OccupancyGrid grid, shiftedGrid;
  OccupancyGrid scanGrid;  // the same frames as band scans on the car, fused at the car's pose
  std::size_t frames = 0;
  double insertMs = 0, renderMs = 0;
};

const PaperRoomMap& paperRoomMap() {
  static std::unique_ptr<PaperRoomMap> m;
  if (m) return *m;
  m = std::make_unique<PaperRoomMap>();
  m->scenario = world::loadScenario(test::paperRoomPath());
  // LIGHTNAV_MAPPING_SET="key=value key=value" overrides [mapping] keys (the ablations of docs/mapping.md).
  if (const char* set = std::getenv("LIGHTNAV_MAPPING_SET"))
    for (const std::string& kv : splitFields(set)) {
      const std::size_t eq = kv.find('=');
      if (eq != std::string::npos) m->scenario.config.set("mapping", kv.substr(0, eq), kv.substr(eq + 1));
    }
  m->options = MappingOptions::fromConfig(m->scenario.config);
  const world::Room& r = m->scenario.room;
  m->room = {r.minX(), r.maxX(), r.minY(), r.maxY()};
  const MapExtent extent{r.minX() - 0.25, r.maxX() + 0.25, r.minY() - 0.25, r.maxY() + 0.25};
  GridBuilder builder(extent, m->options.grid), shifted(extent, m->options.grid);
  GridBuilder scans(extent, m->options.grid);
  render::Renderer renderer(m->scenario, render::RenderOptions::fromConfig(m->scenario.config));
  render::RgbdFrame frame;
  const std::vector<Pose2> poses = test::routePoses(test::paperRoomRoute(), 0.1, deg2rad(10));
  using Clock = std::chrono::steady_clock;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto t0 = Clock::now();
    renderer.render(poses[i], i / 30.0, i, frame);
    const auto t1 = Clock::now();
    builder.insert(frame, frame.sensor_in_world);
    const auto t2 = Clock::now();
    render::Pose3 moved = frame.sensor_in_world;
    moved.x += kPoseOffset.x;
    moved.y += kPoseOffset.y;
    shifted.insert(frame, moved);
    scans.insert(makeBandScan(frame, frame.sensor_on_car, m->options.grid), poses[i]);
    m->renderMs += std::chrono::duration<double, std::milli>(t1 - t0).count();
    m->insertMs += std::chrono::duration<double, std::milli>(t2 - t1).count();
  }
  m->frames = poses.size();
  m->grid = builder.grid();
  m->shiftedGrid = shifted.grid();
  m->scanGrid = scans.grid();
  // LIGHTNAV_MAPPING_OUT=DIR keeps the grid files and costmap.png of the drive (docs/mapping.md).
  if (const char* out = std::getenv("LIGHTNAV_MAPPING_OUT")) {
    saveGrid(out, m->grid);
    writeCostmapImage(joinPath(out, "costmap.png"), inflate(m->grid, m->options.costmap));
  }
  std::printf("[mapping] %zu frames: render %.2f ms/frame, grid insert %.2f ms/frame\n", m->frames,
              m->renderMs / m->frames, m->insertMs / m->frames);
  return *m;
}

// Cells the comparison counts: inside the room, clear of the walls by the extraction's wall margin.
bool awayFromWalls(const PaperRoomMap& m, const Vec2& c) {
  const double w = m.options.extraction.wall_margin;
  return c.x > m.room.min_x + w && c.x < m.room.max_x - w && c.y > m.room.min_y + w && c.y < m.room.max_y - w;
}

TEST(PaperRoomGrid, OccupiedCellsMatchTheTablesFootprints) {
  const PaperRoomMap& m = paperRoomMap();
  const OccupancyGrid& g = m.grid;
  const std::vector<char> truth = test::truthOccupancy(g, m.scenario);
  std::size_t inter = 0, uni = 0, truthCells = 0;
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) {
      if (!awayFromWalls(m, g.cellCenter(cx, cy))) continue;
      const bool t = truth[g.index(cx, cy)], o = g.state(cx, cy) == CellState::Occupied;
      inter += t && o;
      uni += t || o;
      truthCells += t;
    }
  const double iou = double(inter) / double(uni);
  std::printf("[mapping] occupied-cell IoU %.4f (%zu truth cells, %zu in both, %zu in either)\n", iou, truthCells,
              inter, uni);
  EXPECT_GE(iou, 0.9);
  // The walls are in the grid too, and most of the room was seen free.
  EXPECT_GT(double(g.countCells(CellState::Free)) / double(g.cellCount()), 0.6);
}

// Each true table's nearest extracted rectangle: centre and size errors (m).
struct RectErrors {
  double maxCentre = 0, maxSize = 0;
  std::size_t matched = 0;
};

RectErrors compareWithTruth(const std::vector<ExtractedObstacle>& found, const world::Scenario& s, const Vec2& offset) {
  RectErrors e;
  for (const world::Obstacle& o : s.obstacles) {
    const Vec2 c = o.center + offset;
    const auto best = std::min_element(found.begin(), found.end(), [&](const auto& a, const auto& b) {
      return (a.rect.center - c).norm() < (b.rect.center - c).norm();
    });
    if (best == found.end()) continue;
    const double centre = (best->rect.center - c).norm();
    const double size = std::max(std::abs(best->rect.length - std::max(o.length, o.width)),
                                 std::abs(best->rect.width - std::min(o.length, o.width)));
    std::printf("[mapping] %-9s centre error %.3f m, size %.3f x %.3f m (error %.3f m), yaw %.1f deg\n",
                o.name.c_str(), centre, best->rect.length, best->rect.width, size, rad2deg(best->rect.yaw));
    e.maxCentre = std::max(e.maxCentre, centre);
    e.maxSize = std::max(e.maxSize, size);
    ++e.matched;
  }
  return e;
}

TEST(PaperRoomGrid, NineRectanglesWithinFiveCentimetresOfTheTables) {
  const PaperRoomMap& m = paperRoomMap();
  const std::vector<ExtractedObstacle> found = extractObstacles(m.grid, m.options.extraction, m.room);
  ASSERT_EQ(found.size(), 9u);
  const RectErrors e = compareWithTruth(found, m.scenario, {0, 0});
  std::printf("[mapping] rectangles: max centre error %.3f m, max size error %.3f m\n", e.maxCentre, e.maxSize);
  EXPECT_EQ(e.matched, 9u);
  EXPECT_LE(e.maxCentre, 0.05);
  EXPECT_LE(e.maxSize, 0.10);
}

TEST(PaperRoomGrid, TheGridFollowsTheGivenPosesNotTheFramesOwn) {
  const PaperRoomMap& m = paperRoomMap();
  const MapExtent shiftedRoom{m.room.min_x + kPoseOffset.x, m.room.max_x + kPoseOffset.x,
                              m.room.min_y + kPoseOffset.y, m.room.max_y + kPoseOffset.y};
  const std::vector<ExtractedObstacle> found = extractObstacles(m.shiftedGrid, m.options.extraction, shiftedRoom);
  ASSERT_EQ(found.size(), 9u);
  const RectErrors e = compareWithTruth(found, m.scenario, kPoseOffset);
  EXPECT_LE(e.maxCentre, 0.05);
}

// What the mapping drive keeps of each frame (a band scan with the car as its base), fused at the
// car's pose, gives the grid of the frames at their camera poses: the same cells but for a few where
// the hits' 5 mm grid moves a hit across a cell's edge.
TEST(PaperRoomGrid, BandScansOnTheCarGiveTheSameGrid) {
  const PaperRoomMap& m = paperRoomMap();
  ASSERT_EQ(m.scanGrid.cellCount(), m.grid.cellCount());
  std::size_t differ = 0, occupied = 0;
  for (int cy = 0; cy < m.grid.height; ++cy)
    for (int cx = 0; cx < m.grid.width; ++cx) {
      differ += m.grid.state(cx, cy) != m.scanGrid.state(cx, cy);
      occupied += m.grid.state(cx, cy) == CellState::Occupied;
    }
  std::printf("[mapping] band scans on the car: %zu of %zu cells differ (%zu occupied)\n", differ, m.grid.cellCount(), occupied);
  EXPECT_LT(double(differ), 0.01 * double(occupied));
}

TEST(PaperRoomGrid, SavedFilesReadBackAsTheSameCells) {
  const PaperRoomMap& m = paperRoomMap();
  const std::string dir = joinPath(::testing::TempDir(), "lightnav_mapping_paper_room");
  removeTree(dir);
  saveGrid(dir, m.grid);

  const test::MapServerMap independent = test::readMapServer(dir);
  ASSERT_EQ(independent.width, m.grid.width);
  ASSERT_EQ(independent.height, m.grid.height);
  EXPECT_DOUBLE_EQ(independent.resolution, m.grid.resolution);
  EXPECT_DOUBLE_EQ(independent.origin_x, m.grid.origin_x);
  EXPECT_DOUBLE_EQ(independent.origin_y, m.grid.origin_y);
  EXPECT_EQ(independent.yaml.at("mode"), "trinary");
  const OccupancyGrid loaded = loadGrid(dir), gridmap = loadGridMap(joinPath(dir, "grid.gridmap"));
  ASSERT_EQ(loaded.cellCount(), m.grid.cellCount());
  ASSERT_EQ(gridmap.cellCount(), m.grid.cellCount());
  EXPECT_DOUBLE_EQ(gridmap.origin_x, m.grid.origin_x);
  EXPECT_DOUBLE_EQ(gridmap.resolution, m.grid.resolution);
  std::size_t differ = 0, differLoaded = 0, differGridmap = 0;
  for (int cy = 0; cy < m.grid.height; ++cy)
    for (int cx = 0; cx < m.grid.width; ++cx) {
      const CellState s = m.grid.state(cx, cy);
      const int expected = s == CellState::Occupied ? 100 : s == CellState::Free ? 0 : -1;
      differ += independent.value(cx, cy) != expected;
      differLoaded += loaded.state(cx, cy) != s;
      differGridmap += gridmap.state(cx, cy) != s;
    }
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(differLoaded, 0u);
  EXPECT_EQ(differGridmap, 0u);
  removeTree(dir);
}

TEST(PaperRoomGrid, CostmapFigureIsAPng) {
  const PaperRoomMap& m = paperRoomMap();
  const std::string path = joinPath(::testing::TempDir(), "lightnav_mapping_costmap.png");
  const Costmap c = inflate(m.grid, m.options.costmap);
  writeCostmapImage(path, c);
  const std::string png = readWholeFile(path);
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  std::remove(path.c_str());
  // Every occupied cell is lethal, and the cells next to a table are inscribed.
  const OccupancyGrid& g = m.grid;
  std::size_t occupiedNotLethal = 0;
  for (std::size_t i = 0; i < g.cellCount(); ++i) occupiedNotLethal += g.state(i) == CellState::Occupied && c.cost[i] != cost::kLethal;
  EXPECT_EQ(occupiedNotLethal, 0u);
  int cx, cy;
  ASSERT_TRUE(g.cellOf({0.0, -0.5 - 0.1}, cx, cy));
  EXPECT_EQ(c.at(cx, cy), cost::kInscribed);
}

}  // namespace
}  // namespace lightnav::mapping
