#include "atlas_file.h"

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <type_traits>

#include "lightnav/common/error.h"

namespace lightnav::vslam::detail {
namespace {

constexpr char kMagic[8] = {'L', 'N', 'A', 'T', 'L', 'A', 'S', '\0'};
constexpr std::size_t kHeaderSize = 24;
// Hard ceilings far above any real map; a count beyond them is damage, not data.
constexpr std::uint64_t kMaxKeyframes = 1u << 20, kMaxPoints = 1u << 26, kMaxFeatures = 1u << 20;

// The file's encodings of numbers, strings, poses and vectors, over a byte sink: BufferSink appends
// the bytes, CountingSink only counts them (so the one buffer can be sized before it is written).
template <class Sink>
class Encoder {
 public:
  Sink sink;
  template <class T>
  void put(T v) {
    static_assert(std::is_arithmetic_v<T>);
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));  // this project targets little-endian x86-64 / arm64
    sink.append(b, sizeof(T));
  }
  void u32(std::uint32_t v) { put(v); }
  void i32(std::int32_t v) { put(v); }
  void u64(std::uint64_t v) { put(v); }
  void f32(float v) { put(v); }
  void f64(double v) { put(v); }
  void str(const std::string& s) {
    u32(std::uint32_t(s.size()));
    sink.append(s.data(), s.size());
  }
  void bytes(const void* p, std::size_t n) { sink.append(p, n); }
  void pose(const Eigen::Isometry3d& T) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) f64(T.matrix()(r, c));
  }
  void vec3(const Eigen::Vector3d& v) { f64(v.x()), f64(v.y()), f64(v.z()); }
};

struct BufferSink {
  std::string out;
  void append(const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); }
};

struct CountingSink {
  std::size_t n = 0;
  void append(const void*, std::size_t k) { n += k; }
};

using Writer = Encoder<BufferSink>;
using SizeCounter = Encoder<CountingSink>;

class Reader {
 public:
  Reader(const std::string& b, std::size_t begin, const std::string& path) : b_(b), pos_(begin), path_(path) {}
  [[noreturn]] void fail(const std::string& what) const { throw Error(path_ + ": " + what); }
  std::size_t left() const { return b_.size() - pos_; }
  template <class T>
  T get(const char* what) {
    if (left() < sizeof(T)) fail(std::string("truncated payload (while reading ") + what + ")");
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    if constexpr (std::is_floating_point_v<T>)
      if (!std::isfinite(v)) fail(std::string("non-finite number in ") + what);
    return v;
  }
  std::uint32_t u32(const char* w) { return get<std::uint32_t>(w); }
  std::int32_t i32(const char* w) { return get<std::int32_t>(w); }
  float f32(const char* w) { return get<float>(w); }
  double f64(const char* w) { return get<double>(w); }
  // A count of elements of at least `minBytes` each: checked against the bytes left and a ceiling
  // before anything is allocated for it.
  std::size_t count(const char* what, std::size_t minBytes, std::uint64_t ceiling) {
    const std::uint64_t n = get<std::uint64_t>(what);
    if (n > ceiling || (minBytes > 0 && n > left() / minBytes))
      fail(std::string("damaged count of ") + what + " (" + std::to_string(n) + ", more than the file holds)");
    return std::size_t(n);
  }
  std::string str(const char* what) {
    const std::uint32_t n = u32(what);
    if (n > left() || n > 4096) fail(std::string("damaged length of ") + what);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  void bytes(void* p, std::size_t n, const char* what) {
    if (left() < n) fail(std::string("truncated payload (while reading ") + what + ")");
    std::memcpy(p, b_.data() + pos_, n);
    pos_ += n;
  }
  Eigen::Isometry3d pose(const char* what) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) T.matrix()(r, c) = f64(what);
    const Eigen::Matrix3d RtR = T.linear().transpose() * T.linear();
    if (!RtR.isApprox(Eigen::Matrix3d::Identity(), 1e-6) || T.linear().determinant() < 0)
      fail(std::string(what) + " is not a rigid transform");
    return T;
  }
  Eigen::Vector3d vec3(const char* what) {
    const double x = f64(what), y = f64(what), z = f64(what);
    return {x, y, z};
  }

 private:
  const std::string& b_;
  std::size_t pos_;
  const std::string& path_;
};

std::uint32_t crc(const char* p, std::size_t n) {
  uLong c = crc32(0L, Z_NULL, 0);
  while (n > 0) {  // zlib takes uInt lengths
    const uInt chunk = uInt(std::min<std::size_t>(n, 1u << 30));
    c = crc32(c, reinterpret_cast<const Bytef*>(p), chunk);
    p += chunk, n -= chunk;
  }
  return std::uint32_t(c);
}

}  // namespace

namespace {

// The payload, written through `w`: a Writer, or a SizeCounter that only adds up its size, so the
// file's one buffer is allocated once at its final size (a map of a whole room is about 100 MB; a
// buffer grown by doubling and then prefixed with its header would peak near three times that).
template <class Sink>
void encodePayload(const AtlasData& d, Sink& w) {
  const RgbdCamera& c = d.camera;
  w.str(c.name);
  w.i32(c.width), w.i32(c.height);
  for (double v : {c.fx, c.fy, c.cx, c.cy, c.k1, c.k2, c.p1, c.p2, c.k3, c.depth_factor, c.bf, c.readout, c.disparity_sigma})
    w.f64(v);
  w.i32(d.levels);
  w.f64(d.scale);
  const Map& m = d.map;
  w.u64(m.keyframes.size());
  for (const KeyFrame& k : m.keyframes) {
    w.i32(k.bad ? 1 : 0);
    w.template put<std::int64_t>(k.frame);
    w.f64(k.timestamp);
    w.pose(m.keyframePose(k.id));  // a culled keyframe's through its parent: the file keeps no parents
    const FeatureGrid& g = k.features.grid;
    w.f64(g.cell_size), w.f64(g.min_x), w.f64(g.min_y), w.f64(g.max_x), w.f64(g.max_y);
    w.i32(g.cols), w.i32(g.rows);
    w.u64(k.features.size());
    for (std::size_t i = 0; i < k.features.size(); ++i) {
      const Keypoint& p = k.features.keypoints[i];
      for (float v : {p.x, p.y, p.ox, p.oy, p.ux, p.uy, p.angle, p.response, p.depth, p.u_right}) w.f32(v);
      w.i32(p.level);
      w.i32(k.features.grid_id[i]);
      w.i32(k.points[i]);
      w.bytes(k.features.descriptors[i].data(), 32);
    }
    w.u64(k.covisibility.size());
    for (const auto& [other, weight] : k.covisibility) w.i32(other), w.i32(weight);
  }
  w.u64(m.points.size());
  for (const MapPoint& p : m.points) {
    w.i32(p.bad ? 1 : 0);
    w.vec3(p.X);
    w.bytes(p.descriptor.data(), 32);
    w.vec3(p.normal);
    w.f64(p.min_distance), w.f64(p.max_distance);
    w.i32(p.ref_kf), w.i32(p.first_kf), w.i32(p.visible), w.i32(p.found);
    w.u64(p.observations.size());
    for (const auto& [kf, idx] : p.observations) w.i32(kf), w.i32(idx);
  }
}

}  // namespace

std::string encodeAtlas(const AtlasData& d) {
  SizeCounter size;
  encodePayload(d, size);
  Writer w;
  std::string& out = w.sink.out;
  out.reserve(kHeaderSize + size.sink.n);
  w.bytes(kMagic, 8);
  w.u32(Atlas::kFormatVersion);
  w.u32(0);  // the payload's CRC-32, filled in below
  w.u64(size.sink.n);
  encodePayload(d, w);
  const std::uint32_t payloadCrc = crc(out.data() + kHeaderSize, out.size() - kHeaderSize);
  std::memcpy(out.data() + 12, &payloadCrc, 4);
  return std::move(out);
}

AtlasData decodeAtlas(const std::string& b, const std::string& path) {
  const auto fail = [&](const std::string& what) { throw Error(path + ": " + what); };
  if (b.size() < kHeaderSize) fail("truncated (" + std::to_string(b.size()) + " bytes, shorter than the 24-byte header)");
  if (std::memcmp(b.data(), kMagic, 8) != 0) fail("not a lightnav atlas file (wrong magic)");
  std::uint32_t version, storedCrc;
  std::uint64_t length;
  std::memcpy(&version, b.data() + 8, 4);
  std::memcpy(&storedCrc, b.data() + 12, 4);
  std::memcpy(&length, b.data() + 16, 8);
  if (version != Atlas::kFormatVersion)
    fail("atlas format version " + std::to_string(version) + " (this build reads version " +
         std::to_string(Atlas::kFormatVersion) + ")");
  const std::uint64_t present = b.size() - kHeaderSize;
  if (length != present)
    fail(length > present ? "truncated (payload " + std::to_string(present) + " of " + std::to_string(length) + " bytes)"
                          : "trailing bytes after the payload (" + std::to_string(present - length) + ")");
  if (crc(b.data() + kHeaderSize, present) != storedCrc) fail("corrupt (CRC-32 of the payload does not match)");

  Reader r(b, kHeaderSize, path);
  AtlasData d;
  RgbdCamera& c = d.camera;
  c.name = r.str("camera name");
  c.width = r.i32("camera width");
  c.height = r.i32("camera height");
  for (double* v : {&c.fx, &c.fy, &c.cx, &c.cy, &c.k1, &c.k2, &c.p1, &c.p2, &c.k3, &c.depth_factor, &c.bf, &c.readout,
                    &c.disparity_sigma})
    *v = r.f64("camera");
  if (c.width < 1 || c.height < 1 || c.width > 100000 || c.height > 100000 || !(c.fx > 0) || !(c.fy > 0) ||
      !(c.depth_factor > 0) || !(c.disparity_sigma >= 0))
    fail("invalid camera");
  d.levels = r.i32("pyramid levels");
  d.scale = r.f64("pyramid scale");
  if (d.levels < 1 || d.levels > 32 || !(d.scale > 1.0 && d.scale <= 4.0)) fail("invalid pyramid");

  Map& m = d.map;
  const std::size_t nKf = r.count("keyframes", 100, kMaxKeyframes);
  m.keyframes.resize(nKf);
  for (std::size_t ki = 0; ki < nKf; ++ki) {
    KeyFrame& k = m.keyframes[ki];
    k.id = int(ki);
    k.bad = r.i32("keyframe flag") != 0;
    k.frame = long(r.get<std::int64_t>("keyframe frame"));
    k.timestamp = r.f64("keyframe timestamp");
    k.T_cw = r.pose("keyframe pose");
    FeatureGrid& g = k.features.grid;
    g.cell_size = r.f64("grid"), g.min_x = r.f64("grid"), g.min_y = r.f64("grid"), g.max_x = r.f64("grid"), g.max_y = r.f64("grid");
    g.cols = r.i32("grid"), g.rows = r.i32("grid");
    if (g.cols < 1 || g.rows < 1 || g.cols > 10000 || g.rows > 10000 || !(g.cell_size > 0)) fail("keyframe " + std::to_string(ki) + ": invalid grid");
    g.cells.assign(std::size_t(g.cols) * std::size_t(g.rows), {});
    const std::size_t n = r.count("keyframe features", 84, kMaxFeatures);
    k.features.keypoints.resize(n);
    k.features.descriptors.resize(n);
    k.features.grid_id.resize(n);
    k.points.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      Keypoint& p = k.features.keypoints[i];
      for (float* v : {&p.x, &p.y, &p.ox, &p.oy, &p.ux, &p.uy, &p.angle, &p.response, &p.depth, &p.u_right}) *v = r.f32("keypoint");
      p.level = r.i32("keypoint level");
      if (p.level < 0 || p.level >= d.levels) fail("keyframe " + std::to_string(ki) + ": keypoint level " + std::to_string(p.level) + " out of range");
      const int gid = r.i32("keypoint grid id");
      if (gid < -1 || gid >= g.cols * g.rows) fail("keyframe " + std::to_string(ki) + ": grid id out of range");
      k.features.grid_id[i] = gid;
      if (gid >= 0) g.cells[std::size_t(gid)].push_back(int(i));
      k.points[i] = r.i32("keypoint point");
      r.bytes(k.features.descriptors[i].data(), 32, "descriptor");
    }
    const std::size_t nc = r.count("covisibility", 8, kMaxKeyframes);
    for (std::size_t i = 0; i < nc; ++i) {
      const int other = r.i32("covisibility"), weight = r.i32("covisibility");
      if (other < 0 || std::size_t(other) >= nKf || other == int(ki) || weight < 1 || k.covisibility.count(other))
        fail("keyframe " + std::to_string(ki) + ": invalid covisibility entry");
      k.covisibility[other] = weight;
    }
  }
  const std::size_t nP = r.count("points", 124, kMaxPoints);
  m.points.resize(nP);
  for (std::size_t pi = 0; pi < nP; ++pi) {
    MapPoint& p = m.points[pi];
    const std::string at = "point " + std::to_string(pi);
    p.bad = r.i32("point flag") != 0;
    p.X = r.vec3("point position");
    r.bytes(p.descriptor.data(), 32, "point descriptor");
    p.normal = r.vec3("point normal");
    p.min_distance = r.f64("point distances");
    p.max_distance = r.f64("point distances");
    p.ref_kf = r.i32("point reference");
    p.first_kf = r.i32("point first keyframe");
    p.visible = r.i32("point counters");
    p.found = r.i32("point counters");
    if (p.ref_kf < -1 || p.ref_kf >= int(nKf) || p.first_kf < -1 || p.first_kf >= int(nKf)) fail(at + ": keyframe id out of range");
    const std::size_t no = r.count("observations", 8, kMaxKeyframes);
    p.observations.resize(no);
    for (auto& [kf, idx] : p.observations) {
      kf = r.i32("observation"), idx = r.i32("observation");
      if (kf < 0 || std::size_t(kf) >= nKf || idx < 0 || std::size_t(idx) >= m.keyframes[std::size_t(kf)].points.size() ||
          m.keyframes[std::size_t(kf)].points[std::size_t(idx)] != int(pi))
        fail(at + ": observation inconsistent with its keyframe");
    }
    if (!p.bad && (p.observations.empty() || p.ref_kf < 0)) fail(at + ": a good point without observations");
  }
  if (r.left() != 0) fail("trailing bytes in the payload");
  // Every keyframe slot must name a point that lists it back.
  for (const KeyFrame& k : m.keyframes)
    for (std::size_t i = 0; i < k.points.size(); ++i) {
      const int p = k.points[i];
      if (p < -1 || p >= int(nP)) fail("keyframe " + std::to_string(k.id) + ": point id out of range");
      if (p < 0) continue;
      bool listed = false;
      for (const auto& o : m.points[std::size_t(p)].observations) listed = listed || (o.first == k.id && o.second == int(i));
      if (!listed) fail("keyframe " + std::to_string(k.id) + ": point slot inconsistent with the point's observations");
    }
  return d;
}

}  // namespace lightnav::vslam::detail
