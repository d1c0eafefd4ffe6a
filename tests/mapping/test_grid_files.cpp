// grid.pgm + grid.yaml and .gridmap: round trips (an independent map_server reader written in the
// test, MRPT's own gzip reader), strict one-line errors for damaged files, atomic writes, and the
// [mapping] options' validation.
#include <gtest/gtest.h>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/serialization/CArchive.h>

#include <dirent.h>

#include <fstream>
#include <functional>

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/mapping/grid_files.h"
#include "lightnav/mapping/mapping_options.h"
#include "mapping_test_support.h"

namespace lightnav::mapping {
namespace {

// A 7 x 5 grid at 0.1 m with every state and some probabilities near the thresholds.
OccupancyGrid sampleGrid() {
  OccupancyGrid g = OccupancyGrid::covering({-1.0, -0.3, 0.5, 1.0}, 0.1);
  const float values[] = {0.5f, 0.05f, 0.9f, 0.66f, 0.19f, 0.3f, 1.0f, 0.0f};
  for (std::size_t i = 0; i < g.cellCount(); ++i) g.occupancy[i] = values[(i * 3) % 8];
  return g;
}

std::string freshDir(const std::string& name) {
  const std::string dir = joinPath(::testing::TempDir(), "lightnav_mapping_" + name);
  removeTree(dir);
  makeDirectories(dir);
  return dir;
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

std::vector<std::string> filesIn(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d))
      if (e->d_name[0] != '.') names.push_back(e->d_name);
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// `load` must throw one line naming `path` and containing `what`.
void expectOneLineError(const std::function<void()>& load, const std::string& path, const std::string& what) {
  try {
    load();
    ADD_FAILURE() << "no error for " << path << " (expected '" << what << "')";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

TEST(GridFiles, MapServerPairReadsBackAsTheSameCells) {
  const OccupancyGrid g = sampleGrid();
  const std::string dir = freshDir("pair");
  saveGrid(dir, g);
  EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"grid.gridmap", "grid.pgm", "grid.yaml"}));  // no temporaries
  const test::MapServerMap independent = test::readMapServer(dir);
  ASSERT_EQ(independent.width, 7);
  ASSERT_EQ(independent.height, 5);
  EXPECT_EQ(independent.maxval, 255);
  EXPECT_DOUBLE_EQ(independent.origin_x, -1.0);
  EXPECT_DOUBLE_EQ(independent.origin_y, 0.5);
  EXPECT_DOUBLE_EQ(independent.resolution, 0.1);
  const OccupancyGrid loaded = loadGrid(dir);
  ASSERT_EQ(loaded.width, 7);
  ASSERT_EQ(loaded.height, 5);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) {
      const CellState s = g.state(cx, cy);
      EXPECT_EQ(independent.value(cx, cy), s == CellState::Occupied ? 100 : s == CellState::Free ? 0 : -1);
      EXPECT_EQ(loaded.state(cx, cy), s);
    }
  // The image's top row is the grid's highest y: cell (0, 4) is the PGM's first byte.
  const std::uint8_t first = independent.pixels[0];
  EXPECT_EQ(first, g.state(0, 4) == CellState::Free ? 254 : g.state(0, 4) == CellState::Occupied ? 0 : 205);
}

TEST(GridFiles, GridmapRoundTripAndMrptReadsIt) {
  const OccupancyGrid g = sampleGrid();
  const std::string dir = freshDir("gridmap");
  const std::string path = joinPath(dir, "grid.gridmap");
  saveGridMap(path, g);
  const OccupancyGrid back = loadGridMap(path);
  ASSERT_EQ(back.width, g.width);
  ASSERT_EQ(back.height, g.height);
  EXPECT_DOUBLE_EQ(back.resolution, 0.1);
  EXPECT_DOUBLE_EQ(back.origin_x, -1.0);
  EXPECT_DOUBLE_EQ(back.origin_y, 0.5);
  for (std::size_t i = 0; i < g.cellCount(); ++i) {
    EXPECT_EQ(back.state(i), g.state(i)) << "cell " << i << " p " << g.occupancy[i];
    EXPECT_NEAR(back.occupancy[i], g.occupancy[i], 0.02);  // MRPT's 8-bit log-odds
  }
  // MRPT's own reader (gzip stream + serialization) reads the same grid.
  mrpt::io::CFileGZInputStream in(path);
  mrpt::maps::COccupancyGridMap2D map;
  mrpt::serialization::archiveFrom(in) >> map;
  ASSERT_EQ(map.getSizeX(), 7u);
  ASSERT_EQ(map.getSizeY(), 5u);
  EXPECT_NEAR(map.getCell(2, 1), 1.0 - g.occupancy[g.index(2, 1)], 0.02);
  // Saving what was loaded gives the same bytes (the cells' raw values survive).
  const std::string again = joinPath(dir, "again.gridmap");
  saveGridMap(again, back);
  EXPECT_EQ(readWholeFile(again), readWholeFile(path));
}

TEST(GridFiles, DamagedPgmIsOneLineNamingTheFile) {
  const std::string dir = freshDir("bad_pgm");
  saveGrid(dir, sampleGrid());
  const std::string pgm = joinPath(dir, "grid.pgm"), good = readWholeFile(pgm);
  const auto load = [&] { loadGrid(dir); };
  writeBytes(pgm, good.substr(0, good.size() - 9));
  expectOneLineError(load, pgm, "truncated PGM: 26 of 35 pixel bytes");
  writeBytes(pgm, good.substr(0, 20));
  expectOneLineError(load, pgm, "truncated");
  writeBytes(pgm, "P2" + good.substr(2));
  expectOneLineError(load, pgm, "not a binary PGM");
  writeBytes(pgm, good + "xx");
  expectOneLineError(load, pgm, "2 bytes after the pixels");
  std::string bigMaxval = good;
  bigMaxval.replace(bigMaxval.find("\n255\n"), 5, "\n200\n");
  writeBytes(pgm, bigMaxval);
  expectOneLineError(load, pgm, "above maxval 200");
  std::string badSize = good;
  badSize.replace(badSize.find("7 5"), 3, "7 x");
  writeBytes(pgm, badSize);
  expectOneLineError(load, pgm, "no height");
  writeBytes(pgm, "");
  expectOneLineError(load, pgm, "not a binary PGM");
  removeTree(pgm);
  expectOneLineError(load, pgm, "cannot open");
}

TEST(GridFiles, BadYamlIsOneLineNamingTheFile) {
  const std::string dir = freshDir("bad_yaml");
  saveGrid(dir, sampleGrid());
  const std::string yaml = joinPath(dir, "grid.yaml"), good = readWholeFile(yaml);
  const auto load = [&] { loadGrid(dir); };
  const auto withLine = [&](const std::string& key, const std::string& line) {
    std::string text = good;
    const std::size_t at = text.find(key + ":");
    text.replace(at, text.find('\n', at) - at, line);
    writeBytes(yaml, text);
  };
  const struct { const char* key; const char* line; const char* error; } badLines[] = {
      {"resolution", "resolutoin: 0.1", "unknown key 'resolutoin' (did you mean 'resolution'?)"},
      {"resolution", "resolution: fine", "resolution: 'fine' is not a number"},
      {"resolution", "resolution: -0.1", "resolution: -0.1 out of range"},
      {"origin", "origin: [-1, 0.5]", "origin: expected 3 numbers"},
      {"origin", "origin: [-1, 0.5, 0.3]", "yaw 0.3 unsupported"},
      {"negate", "negate: 2", "negate: '2'"},
      {"free_thresh", "free_thresh: 0.7", "free_thresh must be below occupied_thresh"},
      {"mode", "mode: raw", "mode: 'raw' unsupported"},
      {"free_thresh", "", "missing key 'free_thresh'"},
  };
  for (const auto& bad : badLines) {
    withLine(bad.key, bad.line);
    expectOneLineError(load, yaml, bad.error);
  }
  writeBytes(yaml, good + "resolution: 0.1\n");
  expectOneLineError(load, yaml, "line 8: key 'resolution' given twice");
  writeBytes(yaml, good + "just words\n");
  expectOneLineError(load, yaml, "line 8: expected 'key: value'");
  withLine("image", "image: missing.pgm");
  expectOneLineError(load, joinPath(dir, "missing.pgm"), "cannot open");
  // negate 1 reads the image the other way round (map_server's rule).
  withLine("negate", "negate: 1");
  const OccupancyGrid negated = loadGrid(dir), g = sampleGrid();
  std::size_t freeNotOccupied = 0;
  for (std::size_t i = 0; i < g.cellCount(); ++i)
    freeNotOccupied += g.state(i) == CellState::Free && negated.state(i) != CellState::Occupied;
  EXPECT_EQ(freeNotOccupied, 0u);
}

TEST(GridFiles, DamagedGridmapIsOneLineNamingTheFile) {
  const std::string dir = freshDir("bad_gridmap");
  const std::string path = joinPath(dir, "grid.gridmap");
  saveGridMap(path, sampleGrid());
  const std::string good = readWholeFile(path);
  const auto load = [&] { loadGridMap(path); };
  writeBytes(path, good.substr(0, good.size() / 2));
  expectOneLineError(load, path, "truncated gridmap");
  writeBytes(path, good.substr(0, good.size() - 4));  // the gzip trailer's length cut
  expectOneLineError(load, path, "truncated gridmap");
  std::string flipped = good;
  flipped[good.size() / 2] = char(flipped[good.size() / 2] ^ 0x5a);
  writeBytes(path, flipped);
  expectOneLineError(load, path, "corrupt gridmap");
  std::string badCrc = good;
  badCrc[good.size() - 6] = char(badCrc[good.size() - 6] ^ 1);
  writeBytes(path, badCrc);
  expectOneLineError(load, path, "corrupt gridmap (gzip: incorrect data check)");
  writeBytes(path, "image: grid.pgm\n");
  expectOneLineError(load, path, "not an MRPT gridmap (expected a gzip stream)");
  writeBytes(path, good + good);
  expectOneLineError(load, path, "bytes after the gzip stream");
  {  // valid gzip, but not an MRPT serialization
    mrpt::io::CFileGZOutputStream out(path);
    const std::string text = "a gzip-compressed text file, not an MRPT object";
    out.Write(text.data(), text.size());
  }
  expectOneLineError(load, path, "corrupt gridmap (not a readable MRPT serialization)");
  {  // an MRPT serialization of another class
    mrpt::io::CFileGZOutputStream out(path);
    mrpt::maps::CSimplePointsMap points;
    points.insertPoint(1, 2, 3);
    mrpt::serialization::archiveFrom(out) << points;
  }
  expectOneLineError(load, path, "the object is not a COccupancyGridMap2D");
  removeTree(path);
  expectOneLineError(load, path, "cannot open");
}

TEST(GridFiles, AGridOffMrptsLatticeIsAnErrorNotACrash) {
  // A map_server grid may have any origin; MRPT's grid only multiples of its resolution (fuzz_grid).
  const std::string dir = freshDir("off_lattice");
  OccupancyGrid g = sampleGrid();
  g.origin_x += 0.013;
  const std::string path = joinPath(dir, "grid.gridmap");
  expectOneLineError([&] { saveGridMap(path, g); }, path, "is not a multiple of the resolution");
  EXPECT_TRUE(filesIn(dir).empty());  // nothing half written
  saveMapServerGrid(joinPath(dir, "grid.yaml"), joinPath(dir, "grid.pgm"), g);  // map_server's files can
  EXPECT_NEAR(loadMapServerGrid(joinPath(dir, "grid.yaml")).origin_x, g.origin_x, 1e-9);
}

TEST(MappingOptions, DefaultsAndValidation) {
  const MappingOptions d = MappingOptions::fromConfig(Config());
  EXPECT_DOUBLE_EQ(d.grid.resolution, 0.02);
  EXPECT_DOUBLE_EQ(d.grid.z_min, 0.05);
  EXPECT_DOUBLE_EQ(d.costmap.inscribed_radius, 0.25);
  EXPECT_EQ(d.circles.cover, CircleCover::Single);
  const auto load = [](const std::string& body) {
    return MappingOptions::fromConfig(Config::fromText("[mapping]\n" + body, "m.ini"));
  };
  const MappingOptions o = load("resolution = 0.05\nz_max = 0.8\ncircle_cover = multiple\nmax_circles = 4\n"
                                "inflation_radius = 1.0\ntrack_unknown = false\nmerge_distance = 0.2\n"
                                "keep_scan_distance = 0\nkeep_scan_angle_deg = 10\n");
  EXPECT_DOUBLE_EQ(o.grid.resolution, 0.05);
  EXPECT_DOUBLE_EQ(o.grid.z_max, 0.8);
  EXPECT_EQ(o.circles.cover, CircleCover::Multiple);
  EXPECT_EQ(o.circles.max_circles, 4);
  EXPECT_DOUBLE_EQ(o.costmap.inflation_radius, 1.0);
  EXPECT_FALSE(o.costmap.track_unknown);
  EXPECT_DOUBLE_EQ(o.extraction.merge_distance, 0.2);
  EXPECT_DOUBLE_EQ(o.kept_scans.min_distance, 0.0);
  EXPECT_NEAR(o.kept_scans.min_angle, 10 * M_PI / 180, 1e-12);
  const auto expectError = [&](const std::string& body, const std::string& what) {
    try {
      load(body);
      ADD_FAILURE() << body;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  };
  expectError("z_mx = 0.8\n", "m.ini: [mapping] z_mx");
  expectError("z_mx = 0.8\n", "did you mean 'z_max'");
  expectError("z_min = 0.5\nz_max = 0.4\n", "[mapping] z_max");
  expectError("resolution = 0\n", "[mapping] resolution");
  expectError("inscribed_radius = 0.6\n", "[mapping] inflation_radius");
  expectError("circle_cover = several\n", "[mapping] circle_cover");
  expectError("free_thresh = 0.7\n", "[mapping] free_thresh");
  expectError("keep_scan_distance = -0.1\n", "[mapping] keep_scan_distance");
  expectError("keep_scan_angle_deg = 120\n", "[mapping] keep_scan_angle_deg");
  // A caller may read its own keys from the same section first.
  const Config withRoute = Config::fromText("[mapping]\nroute = 0 0 1 1\nresolution = 0.05\n", "r.ini");
  ConfigSection s = withRoute.section("mapping");
  EXPECT_EQ(s.numbers("route", {}, 2, 100, "x y ...").size(), 4u);
  EXPECT_DOUBLE_EQ(MappingOptions::loadFrom(s).grid.resolution, 0.05);
}

}  // namespace
}  // namespace lightnav::mapping
