// The tracker's states and outputs: textureless, blank and depth-less frames are lost without an
// exception; a static textured scene is tracked at the origin with a proper covariance; the pose as
// an MRPT CPose3DPDFGaussian; the real TUM sequence (skipped without ../shared/data) within the
// accuracy target, without lost frames, and deterministic, also whatever OpenCV's global RNG holds,
// and with the frames read, decoded and their features extracted beforehand on other threads.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <memory>

#include "tum_data.h"
#include "lightnav/common/error.h"
#include "lightnav/common/random.h"
#include "lightnav/vslam/atlas.h"
#include "lightnav/vslam/frame_pipeline.h"
#include "lightnav/vslam/mrpt_pose.h"
#include "lightnav/vslam/tracker.h"
#include "lightnav/vslam/trajectory.h"
#include "lightnav/vslam/tum_reader.h"

using namespace lightnav;
using namespace lightnav::vslam;

namespace {

RgbdInput frameOf(const cv::Mat& grey, double t, std::uint16_t depth = 10000) {
  RgbdInput in;
  in.timestamp = t;
  in.width = grey.cols, in.height = grey.rows;
  in.gray.assign(grey.data, grey.data + grey.total());
  if (depth > 0) in.depth.assign(grey.total(), depth);
  return in;
}

cv::Mat texture(int seed) {
  cv::Mat img(480, 640, CV_8U, cv::Scalar(120));
  Random rng{std::uint64_t(seed)};
  for (int i = 0; i < 1500; ++i) {
    const cv::Point c(int(rng.uniform(0, 640)), int(rng.uniform(0, 480)));
    const int v = int(rng.uniform(0, 255));
    if (i % 3 == 0) cv::circle(img, c, int(rng.uniform(3, 12)), cv::Scalar(v), -1);
    else cv::rectangle(img, c, c + cv::Point(int(rng.uniform(4, 25)), int(rng.uniform(4, 25))), cv::Scalar(v), -1);
  }
  cv::GaussianBlur(img, img, cv::Size(3, 3), 0.8);
  return img;
}

RgbdCamera camera() { return tumCamera("fr3"); }


// Tracks `frames` with a fresh tracker (seed 1), setting cv::theRNG() to an unrelated state drawn
// from `rngSeed` before every frame, and checks that the frame leaves that state as it was.
std::vector<FrameResult> trackWithGlobalRngStates(const RgbdCamera& cam, const std::vector<RgbdInput>& frames,
                                                  std::uint64_t rngSeed) {
  Tracker t(cam, TrackerOptions{}, 1);
  Random unrelated(rngSeed);
  std::vector<FrameResult> out;
  for (const RgbdInput& f : frames) {
    const std::uint64_t state = unrelated.nextU64();
    cv::theRNG().state = state;
    out.push_back(t.track(f));
    EXPECT_EQ(cv::theRNG().state, state) << "frame " << out.size() - 1 << ": the tracker changed cv::theRNG()";
  }
  return out;
}

// The same frames tracked twice give identical results though cv::theRNG() held unrelated states.
// A tracker that reseeded the global RNG fails the state check in trackWithGlobalRngStates; one that
// drew from it without reseeding fails here (its RANSAC samples would differ between the runs).
void expectSameTracking(const std::vector<FrameResult>& a, const std::vector<FrameResult>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].state, b[i].state) << "frame " << i;
    EXPECT_TRUE(a[i].T_wc.isApprox(b[i].T_wc, 0)) << "frame " << i;
    EXPECT_EQ(a[i].flow_inliers, b[i].flow_inliers) << "frame " << i;
    EXPECT_EQ(a[i].culled_epipolar, b[i].culled_epipolar) << "frame " << i;
    EXPECT_EQ(a[i].inliers, b[i].inliers) << "frame " << i;
  }
}

}  // namespace

TEST(Tracker, TexturelessAndBlankFramesAreLostWithoutThrowing) {
  Tracker t(camera(), TrackerOptions{});
  cv::Mat gradient(480, 640, CV_8U);
  for (int r = 0; r < 480; ++r)
    for (int c = 0; c < 640; ++c) gradient.at<std::uint8_t>(r, c) = std::uint8_t(c * 255 / 639);
  const std::vector<cv::Mat> frames = {cv::Mat::zeros(480, 640, CV_8U), cv::Mat(480, 640, CV_8U, cv::Scalar(128)), gradient};
  double time = 0;
  for (const cv::Mat& m : frames) {
    FrameResult r;
    ASSERT_NO_THROW(r = t.track(frameOf(m, time += 0.033)));
    EXPECT_EQ(r.state, TrackingState::Lost);
    EXPECT_EQ(r.reason, "no texture");
    EXPECT_LT(r.features, TrackerOptions{}.min_features);
    EXPECT_TRUE(r.covariance.isZero());
  }
  EXPECT_EQ(t.stats().keyframes, 0u);
}

TEST(Tracker, DepthlessFramesAreLostWithoutThrowing) {
  Tracker t(camera(), TrackerOptions{});
  const cv::Mat img = texture(3);
  FrameResult r;
  ASSERT_NO_THROW(r = t.track(frameOf(img, 0.0, 0)));  // no depth image at all
  EXPECT_EQ(r.state, TrackingState::Lost);
  EXPECT_EQ(r.reason, "no depth");
  RgbdInput zeros = frameOf(img, 0.033);
  std::fill(zeros.depth.begin(), zeros.depth.end(), 0);  // a depth image without readings
  ASSERT_NO_THROW(r = t.track(zeros));
  EXPECT_EQ(r.state, TrackingState::Lost);
  EXPECT_EQ(r.reason, "no depth");
  EXPECT_GT(r.features, 500);
  EXPECT_EQ(r.features_with_depth, 0);
}

TEST(Tracker, AFrameOfTheWrongSizeIsAnError) {
  Tracker t(camera(), TrackerOptions{});
  EXPECT_THROW(t.track(frameOf(cv::Mat(240, 320, CV_8U, cv::Scalar(0)), 0)), Error);
  RgbdInput bad = frameOf(texture(1), 0);
  bad.gray.resize(100);
  EXPECT_THROW(t.track(bad), Error);
}

TEST(Tracker, StaticSceneStaysAtTheOriginAndRecoversAfterBlankFrames) {
  Tracker t(camera(), TrackerOptions{}, 1);
  const cv::Mat img = texture(4);
  double time = 0;
  const FrameResult first = t.track(frameOf(img, time));
  EXPECT_EQ(first.state, TrackingState::Ok);
  EXPECT_TRUE(first.initialized_map);
  EXPECT_TRUE(first.keyframe);
  for (int i = 0; i < 5; ++i) {
    const FrameResult r = t.track(frameOf(img, time += 0.033));
    ASSERT_EQ(r.state, TrackingState::Ok) << r.reason;
    EXPECT_LT(r.T_wc.translation().norm(), 1e-3);
    EXPECT_LT(Eigen::AngleAxisd(r.T_wc.linear()).angle(), 1e-4);
    EXPECT_GT(r.inliers, 500);
    // A proper covariance: symmetric positive definite, millimetres for this many points (a single
    // plane 2 m away leaves sideways motion partly traded against rotation).
    const Eigen::SelfAdjointEigenSolver<Matrix6d> es(r.covariance);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0);
    EXPECT_LT(std::sqrt(r.covariance(0, 0)), 5e-3);
  }
  // Blank frames: lost; the same scene afterwards: tracked again at the origin.
  for (int i = 0; i < 3; ++i) EXPECT_EQ(t.track(frameOf(cv::Mat::zeros(480, 640, CV_8U), time += 0.033)).state, TrackingState::Lost);
  const FrameResult back = t.track(frameOf(img, time += 0.033));
  EXPECT_EQ(back.state, TrackingState::Ok) << back.reason;
  EXPECT_FALSE(back.initialized_map);
  EXPECT_LT(back.T_wc.translation().norm(), 1e-3);
}

TEST(Tracker, NoiseJumpsAndHolesNeverThrow) {
  // Random noise images with random depth, jumps between unrelated textures, half-empty depth,
  // blank frames: whatever the states, no exception and finite poses; the lost-then-new-map path
  // is taken.
  Tracker t(camera(), TrackerOptions{}, 3);
  Random rng{99};
  double time = 0;
  int newMaps = 0;
  for (int i = 0; i < 60; ++i) {
    cv::Mat img;
    RgbdInput in;
    switch (i % 6) {
      case 0: img = texture(10 + i); break;
      case 1: img = texture(10 + i - 1); break;  // the same scene again
      case 2: img = cv::Mat(480, 640, CV_8U); cv::randu(img, 0, 256); break;
      case 3: img = cv::Mat::zeros(480, 640, CV_8U); break;
      default: img = texture(500 + i); break;
    }
    in = frameOf(img, time += 0.033);
    for (std::size_t k = 0; k < in.depth.size(); ++k) in.depth[k] = rng.uniform() < 0.5 ? 0 : std::uint16_t(rng.uniform(1000, 30000));
    if (i % 7 == 0) in.depth.clear();
    FrameResult r;
    ASSERT_NO_THROW(r = t.track(in)) << "frame " << i;
    EXPECT_TRUE(r.T_wc.matrix().allFinite()) << "frame " << i;
    EXPECT_TRUE(r.covariance.allFinite()) << "frame " << i;
    newMaps += r.initialized_map;
  }
  EXPECT_GE(newMaps, 2);
}

TEST(Tracker, PoseAsMrptGaussian) {
  Vector6d xi;
  xi << 0.5, -0.2, 1.0, 0.3, -0.4, 0.2;
  const Eigen::Isometry3d T = expSE3(xi);
  Matrix6d cov = Matrix6d::Zero();
  cov.diagonal() << 1e-4, 4e-4, 9e-4, 1e-6, 4e-6, 9e-6;
  const mrpt::poses::CPose3DPDFGaussian pdf = toPosePdf(T, cov);
  EXPECT_TRUE(toIsometry(pdf.mean).isApprox(T, 1e-9));
  // Position block: the right perturbation's translation rotated into the world.
  const Eigen::Matrix3d P = T.linear() * cov.topLeftCorner<3, 3>() * T.linear().transpose();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(pdf.cov(r, c), P(r, c), 1e-6 * P.norm());
  Matrix6d C;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) C(r, c) = pdf.cov(r, c);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6d>(C).eigenvalues().minCoeff(), 0);
}

// The must-show of docs/tracker.md on real Kinect data. Skips when the shared data are absent.
TEST(TrackerTum, Fr1RpyHead120WithinTargetNoLostFramesDeterministic) {
  const std::string dir = lightnav::test::tumFolder("tum_fr1_rpy_head120");
  LIGHTNAV_SKIP_WITHOUT_TUM(dir);
  const TumSequence seq = TumSequence::open(dir);
  const RgbdCamera cam = tumCamera("fr1");
  std::vector<RgbdInput> frames;
  for (std::size_t i = 0; i < seq.size(); ++i) frames.push_back(seq.load(i, cam));
  const auto run = [&](std::uint64_t seed) {
    Tracker t(cam, TrackerOptions{}, seed);
    std::vector<StampedPose> est;
    int lost = 0;
    for (const auto& f : frames) {
      const FrameResult r = t.track(f);
      if (r.state == TrackingState::Ok) est.push_back({r.timestamp, r.T_wc});
      else ++lost;
    }
    return std::make_pair(est, lost);
  };
  const auto [a, lostA] = run(1);
  EXPECT_EQ(lostA, 0);
  ASSERT_EQ(a.size(), seq.size());
  const TrajectoryErrors e = evaluateTrajectory(a, seq.groundTruth());
  EXPECT_LE(e.ate_rmse_m, 0.025);
  const auto [b, lostB] = run(1);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(a[i].T_wc.isApprox(b[i].T_wc, 0)) << "frame " << i;
  (void)lostB;
}

// A textured plane sliding sideways (synthetic, always runs).
TEST(Tracker, ResultsDoNotDependOnTheGlobalRngState) {
  const cv::Mat img = texture(5);
  std::vector<RgbdInput> frames;
  for (int k = 0; k < 8; ++k) {
    cv::Mat shifted;
    const cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, 2.0 * k, 0, 1, 0.5 * k);
    cv::warpAffine(img, shifted, M, img.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    frames.push_back(frameOf(shifted, 0.033 * k));
  }
  const auto a = trackWithGlobalRngStates(camera(), frames, 11);
  const auto b = trackWithGlobalRngStates(camera(), frames, 12);
  expectSameTracking(a, b);
  int ok = 0;
  for (const FrameResult& r : a) ok += r.state == TrackingState::Ok;
  EXPECT_EQ(ok, int(frames.size()));
}

// Real Kinect frames, where the epipolar RANSAC runs on every frame after the first (skips when the
// shared data are absent).
TEST(TrackerTum, ResultsDoNotDependOnTheGlobalRngState) {
  const std::string dir = lightnav::test::tumFolder("tum_fr1_rpy_head120");
  LIGHTNAV_SKIP_WITHOUT_TUM(dir);
  const TumSequence seq = TumSequence::open(dir);
  const RgbdCamera cam = tumCamera("fr1");
  std::vector<RgbdInput> frames;
  for (std::size_t i = 0; i < std::min<std::size_t>(seq.size(), 40); ++i) frames.push_back(seq.load(i, cam));
  const auto a = trackWithGlobalRngStates(cam, frames, 21);
  const auto b = trackWithGlobalRngStates(cam, frames, 22);
  expectSameTracking(a, b);
  int withF = 0;
  for (const FrameResult& r : a) withF += r.flow_inliers > 0;
  EXPECT_GE(withF, int(frames.size()) / 2);  // the RANSAC did run
}

// Features extracted on pipeline threads (prepared_frame.h, frame_pipeline.h) give what the tracker
// gives when it extracts them itself: the same poses, matches and keyframes.
TEST(Tracker, FramesPreparedOnOtherThreadsTrackAsTheirImages) {
  const cv::Mat img = texture(9);
  std::vector<RgbdInput> frames;
  for (int k = 0; k < 12; ++k) {
    cv::Mat shifted;
    const cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, 1.5 * k, 0, 1, -0.5 * k);
    cv::warpAffine(img, shifted, M, img.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    frames.push_back(frameOf(shifted, 0.033 * k));
  }
  Tracker direct(camera(), TrackerOptions{}, 1);
  std::vector<FrameResult> a;
  for (const RgbdInput& f : frames) a.push_back(direct.track(f));
  for (int threads : {1, 2, 3}) {
    Tracker prepared(camera(), TrackerOptions{}, 1);
    const auto makeSource = [&]() -> FrameSource {
      auto extractor = std::make_shared<FeatureExtractor>(prepared.camera(), prepared.options().extractor);
      return [&, extractor](std::size_t i, PreparedFrame& f) {
        if (i >= frames.size()) return false;
        f.input = frames[i];
        prepareFeatures(*extractor, f);
        return true;
      };
    };
    FramePipeline pipeline(makeSource, threads);
    std::vector<FrameResult> b;
    while (const PreparedFrame* f = pipeline.next()) b.push_back(prepared.track(*f));
    expectSameTracking(a, b);
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
      EXPECT_EQ(a[i].features, b[i].features) << threads << " threads, frame " << i;
      EXPECT_EQ(a[i].keyframe, b[i].keyframe) << threads << " threads, frame " << i;
      EXPECT_EQ(a[i].map_matches, b[i].map_matches) << threads << " threads, frame " << i;
    }
  }
  int ok = 0;
  for (const FrameResult& r : a) ok += r.state == TrackingState::Ok;
  EXPECT_EQ(ok, int(frames.size()));
}

TEST(Tracker, FeaturesPreparedOnAnotherGridAreAnError) {
  TrackerOptions coarse;
  coarse.extractor.cell_size = 64;
  const FeatureExtractor other(camera(), coarse.extractor);
  PreparedFrame f;
  f.input = frameOf(texture(3), 0);
  prepareFeatures(other, f);
  Tracker t(camera(), TrackerOptions{}, 1);
  EXPECT_THROW(t.track(f), Error);
  prepareFeatures(FeatureExtractor(t.camera(), t.options().extractor), f);
  EXPECT_EQ(t.track(f).features, int(f.features.size()));
}

// Real frames read, decoded and extracted on the pipeline's thread (tumFrameSource), as
// `lightnav track --threads 2` does, against frames loaded and tracked on this one (skips when the
// shared data are absent).
TEST(TrackerTum, Fr1RpyOnTheFramePipelineAsOnOneThread) {
  const std::string dir = lightnav::test::tumFolder("tum_fr1_rpy_head120");
  LIGHTNAV_SKIP_WITHOUT_TUM(dir);
  const TumSequence seq = TumSequence::open(dir);
  const RgbdCamera cam = tumCamera("fr1");
  const std::size_t n = std::min<std::size_t>(seq.size(), 40);
  Tracker direct(cam, TrackerOptions{}, 1);
  std::vector<FrameResult> a;
  for (std::size_t i = 0; i < n; ++i) a.push_back(direct.track(seq.load(i, cam)));
  Tracker piped(cam, TrackerOptions{}, 1);
  FramePipeline pipeline([&] { return tumFrameSource(seq, n, piped.camera(), piped.options().extractor); }, 2);
  std::vector<FrameResult> b;
  while (const PreparedFrame* f = pipeline.next()) {
    EXPECT_GT(f->load_ms, 0);
    b.push_back(piped.track(*f));
  }
  expectSameTracking(a, b);
  EXPECT_EQ(b.size(), n);
}

TEST(Tracker, AReleasedAtlasIsTheMapAndTheTrackerTracksNoMore) {
  Tracker t(camera(), TrackerOptions{}, 1);
  const cv::Mat img = texture(4);
  double time = 0;
  for (int i = 0; i < 4; ++i) ASSERT_EQ(t.track(frameOf(img, time += 0.033)).state, TrackingState::Ok);
  const Atlas copied = t.atlas();
  const Atlas moved = t.releaseAtlas();
  EXPECT_EQ(moved.keyframeCount(), copied.keyframeCount());
  EXPECT_EQ(moved.pointCount(), copied.pointCount());
  EXPECT_GT(moved.pointCount(), 500u);
  EXPECT_EQ(moved.reprojectionCost(), copied.reprojectionCost());
  EXPECT_EQ(t.stats().map_points, 0u);
  EXPECT_THROW(t.track(frameOf(img, time += 0.033)), Error);
  EXPECT_THROW(t.keyframePose(0), Error);
}
