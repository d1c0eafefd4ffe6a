#include "lightnav/vslam/tum_reader.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/common/text.h"
#include "lightnav/render/image_file_check.h"
#include "image_file.h"
#include "png_decoder.h"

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
  std::vector<Listed> out;
  forEachContentLine(readWholeFile(path), [&](int n, const std::string& t) {
    const auto f = whitespaceFields(t);
    const auto ts = f.size() == 2 ? parseDouble(f[0]) : std::nullopt;
    if (!ts) throw Error(path + ":" + std::to_string(n) + ": expected 'timestamp filename', got '" + shorten(t) + "'");
    if (!out.empty() && *ts < out.back().t)
      throw Error(path + ":" + std::to_string(n) + ": timestamp " + f[0] + " is earlier than the line before (expected increasing timestamps)");
    out.push_back({*ts, f[1], n});
  });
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
    forEachContentLine(readWholeFile(assoc), [&](int n, const std::string& t) {
      const auto f = whitespaceFields(t);
      const auto tr = f.size() == 4 ? parseDouble(f[0]) : std::nullopt;
      const auto td = f.size() == 4 ? parseDouble(f[2]) : std::nullopt;
      if (!tr || !td)
        throw Error(assoc + ":" + std::to_string(n) + ": expected 't_rgb rgb_file t_depth depth_file', got '" + shorten(t) + "'");
      if (!s.frames_.empty() && *tr < s.frames_.back().t_rgb)
        throw Error(assoc + ":" + std::to_string(n) + ": timestamp " + f[0] + " is earlier than the line before (expected increasing timestamps)");
      const std::string where = "rgbd_assoc.txt line " + std::to_string(n);
      s.frames_.push_back({*tr, *td, joinPath(dir, f[1]), joinPath(dir, f[3]), where, where});
    });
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

// The image file's bytes, structurally checked, in a buffer of this thread reused from frame to
// frame (`which`: 0 colour, 1 depth): fresh megabyte buffers per frame cost page faults and
// zero-fills comparable to the decoding itself.
const std::string& readImageFile(const std::string& path, const std::string& origin, int which) {
  thread_local std::string buffers[2];
  std::string& bytes = buffers[which];
  readWholeFile(path, bytes);
  const std::string problem = render::imageFileProblem(bytes);
  if (!problem.empty()) throw Error(path + " (" + origin + "): cannot decode the image: " + problem);
  return bytes;
}

cv::Mat decodeWithOpenCv(const std::string& bytes, const std::string& path, const std::string& origin, int flags) {
  cv::Mat img;
  try {
    img = cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8U, const_cast<char*>(bytes.data())), flags);
  } catch (const cv::Exception&) {
    img.release();
  }
  if (img.empty()) throw Error(path + " (" + origin + "): cannot decode the image (expected a PNG or JPEG file)");
  return img;
}

// True when the fast PNG path decoded the image; false when OpenCV has to (not a variant it covers).
bool fastPathDecoded(const PngDecodeResult& r, const std::string& path, const std::string& origin) {
  if (r.status == PngDecodeResult::Status::Damaged) throw Error(path + " (" + origin + "): cannot decode the image: " + r.problem);
  return r.status == PngDecodeResult::Status::Decoded;
}

std::string sizeText(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

}  // namespace

void loadGreyImageFile(const std::string& path, const std::string& origin, int& width, int& height,
                       std::vector<std::uint8_t>& grey) {
  const std::string& bytes = readImageFile(path, origin, 0);
  if (isPng(bytes) && fastPathDecoded(decodePngGrey8(bytes, width, height, grey), path, origin)) return;
  const cv::Mat m = decodeWithOpenCv(bytes, path, origin, cv::IMREAD_GRAYSCALE);
  width = m.cols;
  height = m.rows;
  grey.resize(std::size_t(m.cols) * m.rows);
  for (int r = 0; r < m.rows; ++r)
    std::memcpy(grey.data() + std::size_t(r) * m.cols, m.ptr<std::uint8_t>(r), std::size_t(m.cols));
}

RgbdInput TumSequence::load(std::size_t i, const RgbdCamera& camera) const {
  RgbdInput in;
  loadInto(i, camera, in);
  return in;
}

void TumSequence::loadInto(std::size_t i, const RgbdCamera& camera, RgbdInput& in) const {
  const TumFrameEntry& f = frames_.at(i);
  in.width = in.height = 0;
  in.timestamp = f.t_rgb;
  in.depth_time_offset = f.t_depth - f.t_rgb;
  loadGreyImageFile(f.rgb_path, f.rgb_origin, in.width, in.height, in.gray);
  if (in.width != camera.width || in.height != camera.height)
    throw Error(f.rgb_path + " (" + f.rgb_origin + "): image is " + sizeText(in.width, in.height) + " (expected " +
                sizeText(camera.width, camera.height) + " for camera '" + camera.name + "')");

  const std::string& depthBytes = readImageFile(f.depth_path, f.depth_origin, 1);
  int depthWidth = 0, depthHeight = 0;
  if (!isPng(depthBytes) ||
      !fastPathDecoded(decodePngGrey16(depthBytes, depthWidth, depthHeight, in.depth), f.depth_path, f.depth_origin)) {
    const cv::Mat depth = decodeWithOpenCv(depthBytes, f.depth_path, f.depth_origin, cv::IMREAD_UNCHANGED);
    if (depth.type() != CV_16UC1)
      throw Error(f.depth_path + " (" + f.depth_origin + "): not a 16-bit depth image (" + describe(depth) + ")");
    depthWidth = depth.cols;
    depthHeight = depth.rows;
    in.depth.resize(std::size_t(depth.cols) * depth.rows);
    for (int r = 0; r < depth.rows; ++r)
      std::memcpy(in.depth.data() + std::size_t(r) * depth.cols, depth.ptr<std::uint16_t>(r), std::size_t(depth.cols) * 2);
  }
  if (depthWidth != in.width || depthHeight != in.height)
    throw Error(f.depth_path + " (" + f.depth_origin + "): depth image is " + sizeText(depthWidth, depthHeight) +
                " (expected " + sizeText(in.width, in.height) + " as its colour image)");
}

}  // namespace lightnav::vslam
