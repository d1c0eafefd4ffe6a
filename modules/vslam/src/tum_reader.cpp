#include "lightnav/vslam/tum_reader.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <sys/stat.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/common/text.h"

namespace lightnav::vslam {
namespace {

bool isRegularFile(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}
bool isDirectory(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::vector<std::string> whitespaceFields(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> f;
  std::string w;
  while (in >> w) f.push_back(w);
  return f;
}

std::string shorten(const std::string& s) { return s.size() > 60 ? s.substr(0, 57) + "..." : s; }

struct Listed {
  double t;
  std::string name;
  int line;
};

// "timestamp filename" lines of rgb.txt / depth.txt.
std::vector<Listed> readList(const std::string& path) {
  const std::string text = readWholeFile(path);
  std::vector<Listed> out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto f = whitespaceFields(t);
    const auto ts = f.size() == 2 ? parseDouble(f[0]) : std::nullopt;
    if (!ts) throw Error(path + ":" + std::to_string(n) + ": expected 'timestamp filename', got '" + shorten(t) + "'");
    if (!out.empty() && *ts < out.back().t)
      throw Error(path + ":" + std::to_string(n) + ": timestamp " + f[0] + " is earlier than the line before (expected increasing timestamps)");
    out.push_back({*ts, f[1], n});
  }
  return out;
}

}  // namespace

TumSequence TumSequence::open(const std::string& dir, double maxDt) {
  TumSequence s;
  s.dir_ = dir;
  if (!isDirectory(dir)) throw Error(dir + ": not a directory (expected a TUM RGB-D sequence folder)");
  const std::string assoc = joinPath(dir, "rgbd_assoc.txt");
  const std::string rgbList = joinPath(dir, "rgb.txt"), depthList = joinPath(dir, "depth.txt");
  if (isRegularFile(assoc)) {
    s.association_ = "rgbd_assoc.txt";
    std::istringstream in(readWholeFile(assoc));
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const std::string t = trim(line);
      if (t.empty() || t[0] == '#') continue;
      const auto f = whitespaceFields(t);
      const auto tr = f.size() == 4 ? parseDouble(f[0]) : std::nullopt;
      const auto td = f.size() == 4 ? parseDouble(f[2]) : std::nullopt;
      if (!tr || !td)
        throw Error(assoc + ":" + std::to_string(n) + ": expected 't_rgb rgb_file t_depth depth_file', got '" + shorten(t) + "'");
      if (!s.frames_.empty() && *tr < s.frames_.back().t_rgb)
        throw Error(assoc + ":" + std::to_string(n) + ": timestamp " + f[0] + " is earlier than the line before (expected increasing timestamps)");
      const std::string where = "rgbd_assoc.txt line " + std::to_string(n);
      s.frames_.push_back({*tr, *td, joinPath(dir, f[1]), joinPath(dir, f[3]), where, where});
    }
  } else {
    if (!isRegularFile(rgbList)) throw Error(dir + ": no rgbd_assoc.txt and no rgb.txt (expected a TUM RGB-D sequence folder)");
    if (!isRegularFile(depthList)) throw Error(dir + ": no rgbd_assoc.txt and no depth.txt (expected a TUM RGB-D sequence folder)");
    s.association_ = "rgb.txt + depth.txt";
    const auto rgb = readList(rgbList), depth = readList(depthList);
    // associate.py: all pairs within maxDt, closest first, each stamp used once.
    struct Pair {
      double d;
      std::size_t i, j;
    };
    std::vector<Pair> pairs;
    std::size_t lo = 0;
    for (std::size_t i = 0; i < rgb.size(); ++i) {
      while (lo < depth.size() && depth[lo].t < rgb[i].t - maxDt) ++lo;
      for (std::size_t j = lo; j < depth.size() && depth[j].t <= rgb[i].t + maxDt; ++j)
        pairs.push_back({std::abs(depth[j].t - rgb[i].t), i, j});
    }
    std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
    std::vector<int> rgbTo(rgb.size(), -1);
    std::vector<char> depthUsed(depth.size(), 0);
    for (const auto& p : pairs)
      if (rgbTo[p.i] < 0 && !depthUsed[p.j]) rgbTo[p.i] = int(p.j), depthUsed[p.j] = 1;
    for (std::size_t i = 0; i < rgb.size(); ++i) {
      if (rgbTo[i] < 0) continue;
      const Listed& d = depth[std::size_t(rgbTo[i])];
      s.frames_.push_back({rgb[i].t, d.t, joinPath(dir, rgb[i].name), joinPath(dir, d.name),
                           "rgb.txt line " + std::to_string(rgb[i].line), "depth.txt line " + std::to_string(d.line)});
    }
  }
  if (s.frames_.empty())
    throw Error(dir + ": no colour image has a depth image within " + formatNumber(maxDt * 1000) + " ms (expected a TUM RGB-D sequence)");
  for (const auto& f : s.frames_) {
    if (!isRegularFile(f.rgb_path)) throw Error(f.rgb_path + " (" + f.rgb_origin + "): no such image file");
    if (!isRegularFile(f.depth_path)) throw Error(f.depth_path + " (" + f.depth_origin + "): no such image file");
  }
  const std::string gt = joinPath(dir, "groundtruth.txt");
  if (isRegularFile(gt)) s.truth_ = parseTumTrajectory(readWholeFile(gt), gt);
  return s;
}

namespace {
std::string describe(const cv::Mat& m) {
  const int depth = m.depth();
  const char* bits = depth == CV_8U ? "8-bit" : depth == CV_16U ? "16-bit" : depth == CV_32F ? "32-bit float" : "other";
  return std::string(bits) + ", " + std::to_string(m.channels()) + (m.channels() == 1 ? " channel" : " channels");
}

// libpng and libjpeg print their complaints about damaged files straight to stderr, so damaged
// files are recognised here first: a PNG must be a complete chain of chunks with correct CRCs from
// IHDR to IEND, a JPEG must start with SOI and end with EOI. Returns "" or what is wrong.
std::string structuralProblem(const std::string& b) {
  static const char kPng[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
  if (b.size() >= 8 && std::memcmp(b.data(), kPng, 8) == 0) {
    std::size_t pos = 8;
    bool first = true;
    while (true) {
      if (pos + 12 > b.size()) return "truncated PNG (no IEND chunk)";
      const auto u8 = [&](std::size_t i) { return std::uint32_t(static_cast<unsigned char>(b[i])); };
      const std::uint32_t len = u8(pos) << 24 | u8(pos + 1) << 16 | u8(pos + 2) << 8 | u8(pos + 3);
      if (len > b.size() - pos - 12) return "truncated PNG (a chunk runs past the end of the file)";
      const std::string type = b.substr(pos + 4, 4);
      if (first && type != "IHDR") return "damaged PNG (no IHDR chunk first)";
      first = false;
      const std::size_t crcAt = pos + 8 + len;
      const std::uint32_t stored = u8(crcAt) << 24 | u8(crcAt + 1) << 16 | u8(crcAt + 2) << 8 | u8(crcAt + 3);
      const std::uint32_t crc =
          std::uint32_t(crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(b.data() + pos + 4), uInt(len + 4)));
      if (crc != stored) return "damaged PNG (CRC error in chunk " + type + ")";
      if (type == "IEND") return "";
      pos = crcAt + 4;
    }
  }
  if (b.size() >= 2 && static_cast<unsigned char>(b[0]) == 0xFF && static_cast<unsigned char>(b[1]) == 0xD8) {
    std::size_t end = b.size();
    while (end > 2 && (b[end - 1] == 0 || b[end - 1] == '\n' || b[end - 1] == '\r')) --end;  // padding
    if (end < 4 || static_cast<unsigned char>(b[end - 2]) != 0xFF || static_cast<unsigned char>(b[end - 1]) != 0xD9)
      return "truncated JPEG (no end-of-image marker)";
    return "";
  }
  return "not a PNG or JPEG file";
}

cv::Mat decode(const std::string& path, const std::string& origin, int flags) {
  const std::string bytes = readWholeFile(path);
  const std::string problem = structuralProblem(bytes);
  if (!problem.empty()) throw Error(path + " (" + origin + "): cannot decode the image: " + problem);
  cv::Mat img;
  try {
    img = cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8U, const_cast<char*>(bytes.data())), flags);
  } catch (const cv::Exception&) {
    img.release();
  }
  if (img.empty()) throw Error(path + " (" + origin + "): cannot decode the image (expected a PNG or JPEG file)");
  return img;
}
}  // namespace

RgbdInput TumSequence::load(std::size_t i, const RgbdCamera& camera) const {
  const TumFrameEntry& f = frames_.at(i);
  const cv::Mat grey = decode(f.rgb_path, f.rgb_origin, cv::IMREAD_GRAYSCALE);
  const cv::Mat depth = decode(f.depth_path, f.depth_origin, cv::IMREAD_UNCHANGED);
  if (depth.type() != CV_16UC1)
    throw Error(f.depth_path + " (" + f.depth_origin + "): not a 16-bit depth image (" + describe(depth) + ")");
  const auto size = [](const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); };
  if (grey.cols != camera.width || grey.rows != camera.height)
    throw Error(f.rgb_path + " (" + f.rgb_origin + "): image is " + size(grey) + " (expected " + std::to_string(camera.width) +
                "x" + std::to_string(camera.height) + " for camera '" + camera.name + "')");
  if (depth.cols != grey.cols || depth.rows != grey.rows)
    throw Error(f.depth_path + " (" + f.depth_origin + "): depth image is " + size(depth) + " (expected " + size(grey) +
                " as its colour image)");
  RgbdInput in;
  in.timestamp = f.t_rgb;
  in.depth_time_offset = f.t_depth - f.t_rgb;
  in.width = grey.cols;
  in.height = grey.rows;
  in.gray.resize(std::size_t(grey.cols) * grey.rows);
  in.depth.resize(in.gray.size());
  for (int r = 0; r < grey.rows; ++r) {
    std::memcpy(in.gray.data() + std::size_t(r) * grey.cols, grey.ptr<std::uint8_t>(r), std::size_t(grey.cols));
    std::memcpy(in.depth.data() + std::size_t(r) * grey.cols, depth.ptr<std::uint16_t>(r), std::size_t(grey.cols) * 2);
  }
  return in;
}

}  // namespace lightnav::vslam
