// lightnav track: the RGB-D tracker over a recorded sequence (a TUM RGB-D folder).
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "cli_args.h"
#include "commands.h"
#include "lightnav/common/atomic_file.h"
#include "lightnav/common/config.h"
#include "lightnav/common/csv_writer.h"
#include "lightnav/common/error.h"
#include "lightnav/common/interrupt.h"
#include "lightnav/common/json_writer.h"
#include "lightnav/common/stopwatch.h"
#include "lightnav/common/text.h"
#include "lightnav/render/rawlog_probe.h"
#include "lightnav/vslam/frame_pipeline.h"
#include "lightnav/vslam/render_frames.h"
#include "lightnav/vslam/tracker.h"
#include "lightnav/vslam/trajectory.h"
#include "lightnav/vslam/tum_reader.h"
#include "output_dir.h"
#include "progress_bar.h"
#include "tum_args.h"

namespace lightnav::cli {
namespace {

std::vector<OptionSpec> trackOptionSpecs() {
  return {
      {"tum", true, false, "DIR: a TUM RGB-D sequence folder (rgbd_assoc.txt, or rgb.txt + depth.txt; groundtruth.txt)"},
      {"rawlog", true, false, "FILE: an MRPT rawlog of RGB-D observations (e.g. lightnav run --record); camera from the log"},
      {"camera", true, false, "fr1 | fr2 | fr3 | FILE.ini ([intrinsics] fx fy cx cy ...); default from the folder name"},
      {"config", true, false, "FILE.ini whose [vslam] section sets tracker options (other sections are ignored)"},
      {"set", true, true, "vslam.KEY=VALUE: override a tracker option (repeatable)"},
      {"no-epipolar-culling", false, false, "switch the LK epipolar outlier culling off (same as --set vslam.epipolar_culling=false)"},
      {"max-frames", true, false, "N: track only the first N frames"},
      {"seed", true, false, "N: seed of the tracker's random draws (RANSAC); default 1"},
      {"threads", true, false, "N: with N >= 2 the next frames are read, decoded and their features extracted on N - 1 "
                               "threads while one is tracked (same results as 1); with --rawlog at most 2 are used; "
                               "default: one more than the cores (preparing a frame takes about twice as long as "
                               "tracking it, so the preparing threads keep the cores busy)"},
      {"known-start", false, false, "with --rawlog: start where the recorded run started its tracker (the log's start "
                                    "comment), not at the origin: the run's tracker trajectory is reproduced exactly"},
      {"out", true, false, "DIR for trajectory.txt, metrics.json, frames.csv, trajectory.png (default runs/track-<folder>)"},
      {"help", false, false, "show this help"},
  };
}

// --threads: at least 1; more threads than frames ahead could use are refused, not started. The
// default is one more than the cores: the tracking thread needs about half the time a preparing
// thread needs per frame, so with one preparing thread per core the tracking thread fills the gaps
// (docs/PERFORMANCE.md has the figures for 1, 2 and 3 threads on two cores).
int threadsOption(const Args& args) {
  constexpr long long kMaxThreads = 64;
  const auto v = args.value("threads");
  if (!v) {
    const unsigned cores = std::thread::hardware_concurrency();
    return cores <= 1 ? 1 : int(std::min<unsigned>(cores + 1, kMaxThreads));
  }
  const auto n = parseInteger(*v);
  if (!n || *n < 1 || *n > kMaxThreads)
    throw Error("track: --threads " + *v + ": expected an integer from 1 to " + std::to_string(kMaxThreads));
  return int(*n);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / double(v.size());
}

}  // namespace

int trackCommand(const std::vector<std::string>& argv) {
  const auto specs = trackOptionSpecs();
  const Args args(argv, "track", specs);
  if (args.has("help")) {
    std::cout << "usage: lightnav track (--tum DIR | --rawlog FILE) [options]\n"
                 "Runs the RGB-D tracker over a recorded sequence and writes trajectory.txt (TUM format),\n"
                 "metrics.json (frames, lost frames, ms per frame and, with ground truth, ATE and RPE),\n"
                 "frames.csv (per frame) and trajectory.png (top view, estimate vs ground truth).\n"
                 "With --threads N >= 2 the next frames are prepared (read, decoded, ORB features) on other\n"
                 "threads while one is tracked: the outputs are the same as with --threads 1 but for the\n"
                 "wall times (the ms column and fields, the figure's title).\n"
                 "Exit 0: done; 2: bad input.\n\n"
              << optionsHelp(specs);
    return 0;
  }
  if (!args.positional().empty()) throw Error("track: unexpected argument '" + args.positional()[0] + "' (see lightnav track --help)");
  if (args.has("tum") == args.has("rawlog")) throw Error("track: expected --tum DIR or --rawlog FILE (see lightnav track --help)");
  const bool tum = args.has("tum");
  const std::string input = tum ? *args.value("tum") : *args.value("rawlog");
  if (!tum && args.has("camera")) throw Error("track: --camera is for --tum (a rawlog carries its camera's intrinsics)");
  const bool knownStart = args.has("known-start");
  if (tum && knownStart) throw Error("track: --known-start is for --rawlog (a TUM sequence starts at its own first frame)");

  // Tracker options: --config's [vslam], then --set vslam.KEY=VALUE, then --no-epipolar-culling.
  Config cfg = args.has("config") ? Config::fromFile(*args.value("config")) : Config();
  for (const auto& s : args.values("set")) {
    const auto eq = s.find('=');
    if (s.rfind("vslam.", 0) != 0 || eq == std::string::npos || eq <= 6)
      throw Error("track: --set " + s + ": expected vslam.KEY=VALUE");
    cfg.set("vslam", s.substr(6, eq - 6), s.substr(eq + 1));
  }
  if (args.has("no-epipolar-culling")) cfg.set("vslam", "epipolar_culling", "false");
  const vslam::TrackerOptions options = vslam::TrackerOptions::load(cfg);

  std::optional<vslam::RgbdCamera> camera;
  if (tum) {
    camera = tumCameraFor("track: --tum", input, args.value("camera").value_or(""));
  }
  std::uint64_t seed = 1;
  if (const auto v = args.value("seed")) {
    const auto n = parseInteger(*v);
    if (!n || *n < 0) throw Error("track: --seed " + *v + ": expected a non-negative integer");
    seed = std::uint64_t(*n);
  }
  const int threads = threadsOption(args);
  long maxFrames = -1;
  if (const auto v = args.value("max-frames")) {
    const auto n = parseInteger(*v);
    if (!n || *n < 1) throw Error("track: --max-frames " + *v + ": expected a positive integer");
    maxFrames = long(*n);
  }
  std::string stem = baseName(input);
  if (!tum && stem.find('.') != std::string::npos) stem = stem.substr(0, stem.find('.'));
  const std::string out = args.value("out").value_or("runs/track-" + stem);
  checkOutputDirUsable(out);

  // The frame source: a TUM folder (checked up front) or a rawlog (streamed).
  std::optional<vslam::TumSequence> seq;
  std::optional<vslam::RawlogFrames> rawlog;
  std::size_t total = 0;
  if (tum) {
    seq = vslam::TumSequence::open(input);
    total = maxFrames > 0 ? std::min(seq->size(), std::size_t(maxFrames)) : seq->size();
  } else {
    render::probeRawlog(input);  // a file MRPT's reader would crash on is an Error, not a crash
    rawlog.emplace(input);
  }
  // OpenCV's own threads stay off: the parallelism is the frame pipeline's (--threads), whose
  // figures docs/PERFORMANCE.md states.
  cv::setNumThreads(1);

  // A rawlog's camera comes with its first frame, which is read here (the tracker and every
  // worker's extractor need the camera; the start comment precedes it).
  vslam::RgbdInput firstRawlogFrame;
  double firstRawlogLoadMs = 0;
  if (!tum) {
    const auto t0 = SteadyClock::now();
    vslam::RgbdCamera c;
    if (!rawlog->next(firstRawlogFrame, c))
      throw Error(input + ": no RGB-D observation (expected CObservation3DRangeScan frames)");
    firstRawlogLoadMs = msSince(t0);
    camera = c;
  }
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  if (knownStart) {
    const auto known = rawlog->knownStart();
    if (!known) throw Error(input + ": --known-start: the log has no start comment (not a lightnav run --record log)");
    start = *known;
  }
  vslam::Tracker tracker(*camera, options, seed, start);

  // Frame i read, decoded and its features extracted; each source (one per pipeline thread) has its
  // own extractor.
  const auto makeSource = [&]() -> vslam::FrameSource {
    if (tum) return vslam::tumFrameSource(*seq, total, tracker.camera(), tracker.options().extractor);
    auto extractor = std::make_shared<const vslam::FeatureExtractor>(tracker.camera(), tracker.options().extractor);
    return [&, extractor](std::size_t i, vslam::PreparedFrame& f) {
      if (maxFrames > 0 && long(i) >= maxFrames) return false;
      if (i == 0) {
        f.input = std::move(firstRawlogFrame);
        f.load_ms = firstRawlogLoadMs;
      } else {
        const auto t0 = SteadyClock::now();
        vslam::RgbdCamera c;
        if (!rawlog->next(f.input, c)) return false;
        f.load_ms = msSince(t0);
      }
      vslam::prepareFeatures(*extractor, f);
      return true;
    };
  };

  std::vector<vslam::FrameResult> results;
  std::vector<double> trackMs, loadMs;
  ProgressBar bar(total);
  {
    // A rawlog is a stream: one thread reads it, in order.
    vslam::FramePipeline pipeline(makeSource, tum ? threads : std::min(threads, 2));
    while (true) {
      throwIfInterrupted();
      const vslam::PreparedFrame* frame = pipeline.next();
      if (!frame) break;
      loadMs.push_back(frame->load_ms);
      results.push_back(tracker.track(*frame));
      trackMs.push_back(results.back().ms);
      if (tum) bar.update(results.size(), "frame " + std::to_string(results.size()) + "/" + std::to_string(total));
    }
  }  // the pipeline's threads are joined: the rawlog is read no further
  const std::vector<vslam::StampedPose> truth = tum ? seq->groundTruth() : rawlog->groundTruth();

  std::vector<vslam::StampedPose> estimate;
  std::vector<std::size_t> estimateFrame;  // result index of each estimate
  for (std::size_t i = 0; i < results.size(); ++i)
    if (results[i].state == vslam::TrackingState::Ok) estimate.push_back({results[i].timestamp, results[i].T_wc}), estimateFrame.push_back(i);
  vslam::TrajectoryErrors err;
  const bool withTruth = !truth.empty() && estimate.size() >= 3;
  if (withTruth) err = vslam::evaluateTrajectory(estimate, truth);
  std::vector<double> frameError(results.size(), std::nan(""));
  for (const auto& [k, e] : err.position_errors) frameError[estimateFrame[k]] = e;
  int lost = 0, keyframes = 0;
  CsvTable frames({"index", "timestamp", "state", "reason", "keyframe", "features", "features_with_depth", "frame_matches",
                   "rejected_direction", "flow_pairs", "flow_inliers", "culled_epipolar", "map_matches", "inliers", "chi2_per_inlier", "ms",
                   "tx", "ty", "tz", "qx", "qy", "qz", "qw", "sigma_x_m", "sigma_y_m", "sigma_z_m", "ate_error_m"});
  for (const auto& r : results) {
    if (r.state != vslam::TrackingState::Ok) ++lost;
    keyframes += r.keyframe;
    const Eigen::Quaterniond q(r.T_wc.linear());
    const Eigen::Vector3d t = r.T_wc.translation();
    // Position sigmas in the world: the right perturbation's translation part rotated by R_wc.
    const Eigen::Matrix3d Pc = r.T_wc.linear() * r.covariance.topLeftCorner<3, 3>() * r.T_wc.linear().transpose();
    char ts[32];
    std::snprintf(ts, sizeof ts, "%.6f", r.timestamp);
    frames.row().cell(double(r.index)).cell(std::string(ts)).cell(std::string(vslam::toString(r.state))).cell(r.reason)
        .cell(r.keyframe).cell(double(r.features)).cell(double(r.features_with_depth)).cell(double(r.frame_matches))
        .cell(double(r.rejected_direction)).cell(double(r.flow_pairs)).cell(double(r.flow_inliers)).cell(double(r.culled_epipolar))
        .cell(double(r.map_matches)).cell(double(r.inliers)).cell(r.chi2_per_inlier).cell(r.ms).cell(t.x()).cell(t.y()).cell(t.z())
        .cell(q.x()).cell(q.y()).cell(q.z()).cell(q.w()).cell(std::sqrt(std::max(0.0, Pc(0, 0))))
        .cell(std::sqrt(std::max(0.0, Pc(1, 1)))).cell(std::sqrt(std::max(0.0, Pc(2, 2)))).cell(frameError[r.index]);
  }
  const vslam::TrackerStats st = tracker.stats();
  JsonObject j;
  j.add("sequence", stem).add("camera", camera->name).add("input", tum ? "tum" : "rawlog")
      .add("association", tum ? seq->association() : std::string("rawlog"))
      .add("epipolar_culling", options.epipolar_culling).add("seed", (long long)seed)
      .add("frames", int(results.size())).add("tracked_frames", int(estimate.size())).add("lost_frames", lost)
      .add("keyframes", keyframes).add("keyframes_culled", int(st.keyframes_culled)).add("maps_started", int(st.maps_started)).add("map_points", int(st.map_points))
      .add("ms_per_frame_mean", mean(trackMs)).add("ms_per_frame_median", median(trackMs))
      .add("ms_per_frame_max", trackMs.empty() ? 0.0 : *std::max_element(trackMs.begin(), trackMs.end()))
      .add("frames_per_s", mean(trackMs) > 0 ? 1000.0 / mean(trackMs) : 0.0)
      .add("load_ms_per_frame_mean", mean(loadMs))
      .add("local_ba_runs", int(st.local_ba_runs))
      .add("local_ba_ms_mean", st.local_ba_runs ? st.local_ba_ms_total / double(st.local_ba_runs) : 0.0);
  if (withTruth) {
    j.add("ate_rmse_m", err.ate_rmse_m).add("ate_mean_m", err.ate_mean_m).add("ate_median_m", err.ate_median_m)
        .add("ate_max_m", err.ate_max_m).add("ate_pairs", int(err.associated))
        .add("rpe_m_per_s", err.rpe_m_per_s).add("rpe_deg_per_s", err.rpe_deg_per_s).add("rpe_pairs", int(err.rpe_pairs));
  }
  char title[256];
  if (withTruth)
    std::snprintf(title, sizeof title, "%s: ATE RMSE %.2f cm, %d lost of %zu, %.1f ms/frame", stem.c_str(),
                  err.ate_rmse_m * 100, lost, results.size(), mean(trackMs));
  else
    std::snprintf(title, sizeof title, "%s: %d lost of %zu, %.1f ms/frame", stem.c_str(), lost, results.size(), mean(trackMs));
  const std::string png = vslam::trajectoryPlotPng(estimate, withTruth ? truth : std::vector<vslam::StampedPose>{},
                                                   err.alignment, title);

  makeDirectories(out);
  writeFileAtomically(joinPath(out, "trajectory.txt"), "# lightnav track " + stem + ": timestamp tx ty tz qx qy qz qw\n" +
                                                          vslam::formatTumTrajectory(estimate));
  writeFileAtomically(joinPath(out, "frames.csv"), frames.str());
  writeFileAtomically(joinPath(out, "trajectory.png"), png);
  writeFileAtomically(joinPath(out, "metrics.json"), j.str());
  std::cerr << "lightnav: track " << stem << ": " << results.size() << " frames, " << lost << " lost, "
            << formatNumber(mean(trackMs)) << " ms/frame";
  if (withTruth) std::cerr << ", ATE RMSE " << formatNumber(err.ate_rmse_m * 100) << " cm";
  std::cerr << " -> " << out << "\n";
  return 0;
}

}  // namespace lightnav::cli
