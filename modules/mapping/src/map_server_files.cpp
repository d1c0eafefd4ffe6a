// grid.pgm + grid.yaml in ROS map_server's convention (grid_files.h), and saveGrid/loadGrid.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/common/text.h"
#include "lightnav/mapping/grid_files.h"

namespace lightnav::mapping {

namespace {

constexpr unsigned char kPgmFree = 254, kPgmOccupied = 0, kPgmUnknown = 205;

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw Error(path + ": " + what); }

std::string baseName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string dirName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

std::string pgmBytes(const OccupancyGrid& g) {
  std::string out = "P5\n# lightnav occupancy grid (map_server trinary: 254 free, 0 occupied, 205 unknown)\n" +
                    std::to_string(g.width) + " " + std::to_string(g.height) + "\n255\n";
  const std::size_t header = out.size();
  out.resize(header + g.cellCount());
  for (int row = 0; row < g.height; ++row) {  // the image's top row is the grid's highest y
    const int cy = g.height - 1 - row;
    for (int cx = 0; cx < g.width; ++cx) {
      const CellState s = g.state(cx, cy);
      out[header + std::size_t(row) * std::size_t(g.width) + std::size_t(cx)] =
          char(s == CellState::Free ? kPgmFree : s == CellState::Occupied ? kPgmOccupied : kPgmUnknown);
    }
  }
  return out;
}

std::string yamlText(const std::string& image, const OccupancyGrid& g) {
  return "image: " + image + "\nmode: trinary\nresolution: " + formatNumber(g.resolution) + "\norigin: [" +
         formatNumber(g.origin_x) + ", " + formatNumber(g.origin_y) + ", 0]\nnegate: 0\noccupied_thresh: " +
         formatNumber(g.occupied_thresh) + "\nfree_thresh: " + formatNumber(g.free_thresh) + "\n";
}

// The binary PGM's header fields and pixels; strict about every byte.
struct Pgm {
  int width = 0, height = 0, maxval = 0;
  std::string pixels;
};

Pgm parsePgm(const std::string& path, const std::string& bytes) {
  if (bytes.size() < 2 || bytes[0] != 'P' || bytes[1] != '5')
    fail(path, "not a binary PGM (expected the magic number P5)");
  std::size_t pos = 2;
  const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; };
  const auto headerNumber = [&](const char* what) {
    bool sawSpace = false;
    while (pos < bytes.size() && (isSpace(bytes[pos]) || bytes[pos] == '#')) {
      if (bytes[pos] == '#')
        while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
      else
        ++pos;
      sawSpace = true;
    }
    if (!sawSpace) fail(path, std::string("malformed PGM header before the ") + what);
    long long v = 0;
    std::size_t digits = 0;
    while (pos < bytes.size() && bytes[pos] >= '0' && bytes[pos] <= '9' && digits < 10) {
      v = v * 10 + (bytes[pos++] - '0');
      ++digits;
    }
    if (digits == 0) fail(path, std::string("truncated or malformed PGM header: no ") + what);
    if (pos < bytes.size() && !isSpace(bytes[pos]) && bytes[pos] != '#')
      fail(path, std::string("malformed PGM header: bad ") + what);
    return v;
  };
  Pgm p;
  const long long w = headerNumber("width"), h = headerNumber("height"), maxval = headerNumber("maxval");
  if (w <= 0 || h <= 0 || w > 100000 || h > 100000) fail(path, "PGM size " + std::to_string(w) + " x " + std::to_string(h) + " out of range (expected 1 to 100000 each)");
  if (maxval <= 0 || maxval > 255) fail(path, "PGM maxval " + std::to_string(maxval) + " unsupported (expected 1 to 255: 8-bit)");
  if (pos >= bytes.size() || !isSpace(bytes[pos])) fail(path, "truncated PGM: no pixel data");
  ++pos;  // the single whitespace character before the pixels
  p.width = int(w);
  p.height = int(h);
  p.maxval = int(maxval);
  const std::size_t expected = std::size_t(w) * std::size_t(h), got = bytes.size() - pos;
  if (got < expected)
    fail(path, "truncated PGM: " + std::to_string(got) + " of " + std::to_string(expected) + " pixel bytes");
  if (got > expected) fail(path, "corrupt PGM: " + std::to_string(got - expected) + " bytes after the pixels");
  p.pixels = bytes.substr(pos);
  for (std::size_t i = 0; i < expected; ++i)
    if ((unsigned char)p.pixels[i] > p.maxval)
      fail(path, "corrupt PGM: pixel " + std::to_string(i) + " is " + std::to_string((unsigned char)p.pixels[i]) +
                     ", above maxval " + std::to_string(p.maxval));
  return p;
}

// map_server's YAML keys, one "key: value" per line (a flat subset of YAML: comments, quoted image).
std::map<std::string, std::string> parseYaml(const std::string& path, const std::string& text) {
  static const std::vector<std::string> kKeys = {"image", "mode", "resolution", "origin", "negate", "occupied_thresh",
                                                 "free_thresh"};
  if (text.find('\0') != std::string::npos) fail(path, "not a text file");
  std::map<std::string, std::string> kv;
  std::size_t lineNo = 0, begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    ++lineNo;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty() || line == "---") continue;
    const std::size_t colon = line.find(':');
    const std::string where = "line " + std::to_string(lineNo) + ": ";
    if (colon == std::string::npos) fail(path, where + "expected 'key: value', got '" + line + "'");
    const std::string key = trim(line.substr(0, colon)), value = trim(line.substr(colon + 1));
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
      fail(path, where + "unknown key '" + key + "'" + didYouMeanHint(key, kKeys) +
                     " (expected image, mode, resolution, origin, negate, occupied_thresh, free_thresh)");
    if (kv.count(key)) fail(path, where + "key '" + key + "' given twice");
    if (value.empty()) fail(path, where + "key '" + key + "' has no value");
    kv[key] = value;
  }
  for (const char* required : {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"})
    if (!kv.count(required)) fail(path, std::string("missing key '") + required + "'");
  return kv;
}

double yamlNumber(const std::string& path, const std::string& key, const std::string& value, double lo, double hi) {
  const std::optional<double> v = parseDouble(value);
  if (!v) fail(path, key + ": '" + value + "' is not a number");
  if (*v < lo || *v > hi) fail(path, key + ": " + value + " out of range (expected " + formatNumber(lo) + " to " + formatNumber(hi) + ")");
  return *v;
}

std::string unquoted(const std::string& v) {
  if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front()) return v.substr(1, v.size() - 2);
  return v;
}

}  // namespace

void saveMapServerGrid(const std::string& yamlPath, const std::string& pgmPath, const OccupancyGrid& grid) {
  if (dirName(yamlPath) != dirName(pgmPath))
    throw std::invalid_argument("saveMapServerGrid: the PGM must be in the YAML's directory");
  writeFileAtomically(pgmPath, pgmBytes(grid));
  writeFileAtomically(yamlPath, yamlText(baseName(pgmPath), grid));
}

OccupancyGrid loadMapServerGrid(const std::string& yamlPath) {
  const std::map<std::string, std::string> kv = parseYaml(yamlPath, readWholeFile(yamlPath));
  OccupancyGrid g;
  if (kv.count("mode") && kv.at("mode") != "trinary" && kv.at("mode") != "scale")
    fail(yamlPath, "mode: '" + kv.at("mode") + "' unsupported (expected trinary or scale)");
  g.resolution = yamlNumber(yamlPath, "resolution", kv.at("resolution"), 1e-6, 1e3);
  if (!(g.resolution > 0)) fail(yamlPath, "resolution: must be positive (m per cell)");
  const std::string& origin = kv.at("origin");
  if (origin.size() < 2 || origin.front() != '[' || origin.back() != ']')
    fail(yamlPath, "origin: '" + origin + "' is not a list (expected [x, y, yaw])");
  const std::vector<std::string> parts = splitFields(origin.substr(1, origin.size() - 2));
  if (parts.size() != 3) fail(yamlPath, "origin: expected 3 numbers [x, y, yaw], got " + std::to_string(parts.size()));
  g.origin_x = yamlNumber(yamlPath, "origin", parts[0], -1e6, 1e6);
  g.origin_y = yamlNumber(yamlPath, "origin", parts[1], -1e6, 1e6);
  if (yamlNumber(yamlPath, "origin", parts[2], -10, 10) != 0.0)
    fail(yamlPath, "origin: yaw " + parts[2] + " unsupported (expected 0: lightnav grids are not rotated)");
  const std::string& negate = kv.at("negate");
  if (negate != "0" && negate != "1") fail(yamlPath, "negate: '" + negate + "' (expected 0 or 1)");
  g.occupied_thresh = yamlNumber(yamlPath, "occupied_thresh", kv.at("occupied_thresh"), 0, 1);
  g.free_thresh = yamlNumber(yamlPath, "free_thresh", kv.at("free_thresh"), 0, 1);
  if (g.free_thresh >= g.occupied_thresh) fail(yamlPath, "free_thresh must be below occupied_thresh");

  std::string image = unquoted(kv.at("image"));
  if (image.empty()) fail(yamlPath, "image: empty file name");
  if (image.front() != '/') image = joinPath(dirName(yamlPath), image);
  const Pgm pgm = parsePgm(image, readWholeFile(image));
  g.width = pgm.width;
  g.height = pgm.height;
  g.occupancy.resize(g.cellCount());
  const bool negated = negate == "1";
  for (int row = 0; row < g.height; ++row)
    for (int cx = 0; cx < g.width; ++cx) {
      const double v = (unsigned char)pgm.pixels[std::size_t(row) * std::size_t(g.width) + std::size_t(cx)];
      const double p = negated ? v / pgm.maxval : (pgm.maxval - v) / pgm.maxval;
      g.occupancy[g.index(cx, g.height - 1 - row)] = float(p);
    }
  return g;
}

void saveGrid(const std::string& dir, const OccupancyGrid& grid) {
  makeDirectories(dir);
  saveMapServerGrid(joinPath(dir, "grid.yaml"), joinPath(dir, "grid.pgm"), grid);
  saveGridMap(joinPath(dir, "grid.gridmap"), grid);
}

OccupancyGrid loadGrid(const std::string& dir) { return loadMapServerGrid(joinPath(dir, "grid.yaml")); }

}  // namespace lightnav::mapping
