// Matching by projection (eq. 2-3): the mutual (bidirectional) check, the ratio test, the grid
// restriction and the direction check, on hand-made descriptors and on real ORB features.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <climits>
#include <cmath>

#include "lightnav/common/random.h"
#include "lightnav/vslam/features.h"
#include "lightnav/vslam/matching.h"

using namespace lightnav;
using namespace lightnav::vslam;

namespace {

// A descriptor with bits [offset, offset + bits) set.
Descriptor withBits(int bits, int offset = 0) {
  Descriptor d{};
  for (int b = offset; b < offset + bits; ++b) d[std::size_t(b / 8)] |= std::uint8_t(1u << (b % 8));
  return d;
}

FeatureGrid grid640() {
  FeatureGrid g;
  g.cell_size = 32;
  g.min_x = g.min_y = 0;
  g.max_x = 640, g.max_y = 480;
  g.cols = 20, g.rows = 15;
  return g;
}

FeatureSet features(const std::vector<Eigen::Vector2d>& pos, const std::vector<Descriptor>& desc) {
  FeatureSet f;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    Keypoint k;
    k.x = k.ox = k.ux = float(pos[i].x());
    k.y = k.oy = k.uy = float(pos[i].y());
    f.keypoints.push_back(k);
    f.descriptors.push_back(desc[i]);
  }
  assignGrid(f, grid640());
  return f;
}

MatchSource source(const Eigen::Vector2d& p, const Descriptor& d) {
  MatchSource s;
  s.predicted = p;
  s.level = 0;
  s.descriptor = d;
  return s;
}

}  // namespace

TEST(Matching, MutualCheckRejectsAFeatureThatPrefersAnotherSource) {
  // Features f0, f1 and sources s0, s1, all in one cell, with Hamming distances
  //   s0-f0 20, s0-f1 26;  s1-f0 6, s1-f1 4.
  // Forward: s0 -> f0 and s1 -> f1. Backward: f0's best source is s1 (6 < 20), so s0 -> f0 is not
  // mutual and is dropped; f1's best source is s1, so s1 -> f1 stays.
  auto bits = [](std::initializer_list<std::pair<int, int>> ranges) {
    Descriptor d{};
    for (const auto& [a, b] : ranges)
      for (int k = a; k < b; ++k) d[std::size_t(k / 8)] |= std::uint8_t(1u << (k % 8));
    return d;
  };
  const Descriptor f0 = bits({{0, 20}}), f1 = bits({{0, 20}, {100, 106}});
  const Descriptor s0{}, s1 = bits({{0, 18}, {100, 104}});
  ASSERT_EQ(hammingDistance(s0, f0), 20);
  ASSERT_EQ(hammingDistance(s0, f1), 26);
  ASSERT_EQ(hammingDistance(s1, f0), 6);
  ASSERT_EQ(hammingDistance(s1, f1), 4);
  const FeatureSet cur = features({{100, 100}, {104, 102}}, {f0, f1});
  const std::vector<MatchSource> src = {source({101, 101}, s0), source({103, 101}, s1)};
  MatchOptions o;
  o.direction_check = false;
  MatchStats st;
  const auto m = matchByProjection(src, cur, o, nullptr, &st);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].source, 1);
  EXPECT_EQ(m[0].feature, 1);
  EXPECT_EQ(st.rejected_mutual, 1);
  // Without the check, s0 keeps f0.
  o.mutual = false;
  const auto n = matchByProjection(src, cur, o);
  ASSERT_EQ(n.size(), 2u);
  EXPECT_EQ(n[0].source, 0);
  EXPECT_EQ(n[0].feature, 0);
}

TEST(Matching, RatioTestAndMaximumDistance) {
  const Descriptor zero{};
  // Two candidates at 30 and 32 bits: ambiguous at ratio 0.9, accepted at ratio 1.
  const FeatureSet cur = features({{200, 200}, {205, 200}}, {withBits(30), withBits(32, 64)});
  std::vector<MatchSource> src = {source({202, 200}, zero)};
  MatchOptions o;
  o.direction_check = false;
  o.mutual = false;
  o.ratio = 0.9;
  MatchStats st;
  EXPECT_TRUE(matchByProjection(src, cur, o, nullptr, &st).empty());
  EXPECT_EQ(st.rejected_ratio, 1);
  o.ratio = 1.0;
  ASSERT_EQ(matchByProjection(src, cur, o).size(), 1u);
  EXPECT_EQ(matchByProjection(src, cur, o)[0].feature, 0);
  o.max_distance = 25;
  EXPECT_TRUE(matchByProjection(src, cur, o, nullptr, &st).empty());
  EXPECT_EQ(st.rejected_distance, 1);
}

TEST(Matching, OnlySameAndNeighbouringCellsAreSearched) {
  const Descriptor zero{};
  // The identical descriptor sits 3 cells (96 px) away from the prediction: not found with ring 1,
  // found with ring 3.
  const FeatureSet cur = features({{100 + 96, 100}}, {zero});
  std::vector<MatchSource> src = {source({100, 100}, zero)};
  MatchOptions o;
  o.direction_check = false;
  MatchStats st;
  EXPECT_TRUE(matchByProjection(src, cur, o, nullptr, &st).empty());
  EXPECT_EQ(st.no_candidate, 1);
  o.ring = 3;
  EXPECT_EQ(matchByProjection(src, cur, o).size(), 1u);
  // A radius restricts further.
  o.radius = 50;
  EXPECT_TRUE(matchByProjection(src, cur, o).empty());
}

TEST(Matching, DirectionCheckRejectsFlowAgainstThePrediction) {
  const Descriptor zero{};
  // Previous position (300, 200); prediction: 20 px to the right; the candidate lies 20 px to the
  // left (180 degrees off the predicted flow) or 20 px right and 3 px down (about 9 degrees off).
  MatchSource s = source({320, 200}, zero);
  s.has_previous = true;
  s.previous = {300, 200};
  MatchOptions o;
  o.ring = 2;
  MatchStats st;
  EXPECT_TRUE(matchByProjection({s}, features({{280, 200}}, {zero}), o, nullptr, &st).empty());
  EXPECT_EQ(st.rejected_direction, 1);
  EXPECT_EQ(matchByProjection({s}, features({{320, 203}}, {zero}), o).size(), 1u);
  o.direction_check = false;
  EXPECT_EQ(matchByProjection({s}, features({{280, 200}}, {zero}), o).size(), 1u);
}

// A random texture of blobs and bars, and the same texture shifted by (dx, dy).
cv::Mat texture(int seed) {
  cv::Mat img(480, 640, CV_8U, cv::Scalar(120));
  Random rng{std::uint64_t(seed)};
  for (int i = 0; i < 600; ++i) {
    const cv::Point c(int(rng.uniform(0, 640)), int(rng.uniform(0, 480)));
    const int v = int(rng.uniform(0, 255));
    if (i % 3 == 0) cv::circle(img, c, int(rng.uniform(3, 15)), cv::Scalar(v), -1);
    else cv::rectangle(img, c, c + cv::Point(int(rng.uniform(4, 30)), int(rng.uniform(4, 30))), cv::Scalar(v), -1);
  }
  cv::GaussianBlur(img, img, cv::Size(3, 3), 0.8);
  return img;
}

RgbdInput inputOf(const cv::Mat& grey) {
  RgbdInput in;
  in.width = grey.cols, in.height = grey.rows;
  in.gray.assign(grey.data, grey.data + grey.total());
  in.depth.assign(grey.total(), 10000);  // 2 m at 5000 per metre
  return in;
}

TEST(Matching, EveryMatchOnRealOrbFeaturesIsMutual) {
  RgbdCamera cam = tumCamera("fr3");
  FeatureExtractor ex(cam, ExtractorOptions{});
  const cv::Mat a = texture(1);
  cv::Mat b;
  const cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, 6.0, 0, 1, -4.0);
  cv::warpAffine(a, b, M, a.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  const FeatureSet fa = ex.extract(inputOf(a)), fb = ex.extract(inputOf(b));
  ASSERT_GT(fa.size(), 500u);
  ASSERT_GT(fb.size(), 500u);
  std::vector<MatchSource> src;
  for (std::size_t i = 0; i < fa.size(); ++i) {
    MatchSource s = source({fa.keypoints[i].ux + 6.0, fa.keypoints[i].uy - 4.0}, fa.descriptors[i]);
    s.level = fa.keypoints[i].level;
    src.push_back(s);
  }
  MatchOptions o;
  o.direction_check = false;
  const auto matches = matchByProjection(src, fb, o);
  ASSERT_GT(matches.size(), 200u);
  // Brute force over the same candidate sets: within `ring` cells and `level_window` levels.
  const auto candidates = [&](const Eigen::Vector2d& p, double x, double y) {
    int c0, r0, c1, r1;
    fb.grid.cellCoords(p.x(), p.y(), c0, r0);
    fb.grid.cellCoords(x, y, c1, r1);
    return std::abs(c0 - c1) <= o.ring && std::abs(r0 - r1) <= o.ring;
  };
  int correct = 0;
  for (const Match& m : matches) {
    const MatchSource& s = src[std::size_t(m.source)];
    const Keypoint& k = fb.keypoints[std::size_t(m.feature)];
    const int d = hammingDistance(s.descriptor, fb.descriptors[std::size_t(m.feature)]);
    for (std::size_t f = 0; f < fb.size(); ++f) {  // the source's best feature
      const Keypoint& q = fb.keypoints[f];
      if (std::abs(q.level - s.level) > o.level_window || !candidates(s.predicted, q.ux, q.uy)) continue;
      ASSERT_GE(hammingDistance(s.descriptor, fb.descriptors[f]), d);
    }
    for (std::size_t t = 0; t < src.size(); ++t) {  // the feature's best source
      if (std::abs(src[t].level - k.level) > o.level_window || !candidates(src[t].predicted, k.ux, k.uy)) continue;
      ASSERT_GE(hammingDistance(src[t].descriptor, fb.descriptors[std::size_t(m.feature)]), d);
    }
    correct += std::hypot(k.ux - s.predicted.x(), k.uy - s.predicted.y()) < 2.0 * std::pow(1.2, k.level);
  }
  EXPECT_GT(correct, 0.9 * double(matches.size()));  // and nearly all are right
}

TEST(Features, SpreadOverTheGridWithGridIdsAndDepth) {
  RgbdCamera cam = tumCamera("fr3");
  FeatureExtractor ex(cam, ExtractorOptions{});
  const cv::Mat img = texture(2);
  const FeatureSet f = ex.extract(inputOf(img));
  ASSERT_EQ(f.size(), 1000u);
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_EQ(f.grid_id[i], f.grid.cellOf(f.keypoints[i].ux, f.keypoints[i].uy));
    EXPECT_FLOAT_EQ(f.keypoints[i].depth, 2.0f);
    EXPECT_NEAR(f.keypoints[i].u_right, f.keypoints[i].ux - cam.bf / 2.0, 1e-3);
  }
  EXPECT_EQ(f.withDepth(), 1000);
  // Against plain cv::ORB's 1000 strongest: more cells covered, no cell crowded.
  auto orb = cv::ORB::create(1000, 1.2f, 8, 19, 0, 2, cv::ORB::HARRIS_SCORE, 31, 12);
  std::vector<cv::KeyPoint> kps;
  orb->detect(img, kps);
  std::vector<int> plain(f.grid.cells.size(), 0);
  for (const auto& k : kps) {
    const int id = f.grid.cellOf(k.pt.x, k.pt.y);
    if (id >= 0) ++plain[std::size_t(id)];
  }
  int plainCells = 0, plainMax = 0, ourCells = 0, ourMax = 0;
  for (std::size_t c = 0; c < plain.size(); ++c) {
    plainCells += plain[c] > 0, plainMax = std::max(plainMax, plain[c]);
    ourCells += !f.grid.cells[c].empty(), ourMax = std::max(ourMax, int(f.grid.cells[c].size()));
  }
  EXPECT_GE(ourCells, plainCells);
  EXPECT_LT(ourMax, plainMax);
}
