// The loop closer's SE(3) pose graph (pose_graph.h) on a graph shaped like the mapping drive's: a
// ring of keyframes whose odometry drifted in yaw, each tied to its predecessor and to the three
// before it (covisibility edges), closed by one strong loop edge; the first keyframe is the gauge.
//   build/bench/vslam/bench_pose_graph
#include <benchmark/benchmark.h>

#include <cmath>

#include "lightnav/common/random.h"
#include "lightnav/vslam/pose_graph.h"
#include "lightnav/vslam/se3.h"

namespace {

using namespace lightnav;
using namespace lightnav::vslam;

struct Graph {
  std::vector<Eigen::Isometry3d> poses;
  std::vector<PoseGraphEdge> edges;
  std::vector<char> fixed;
};

Graph ring(int n) {
  Graph g;
  Random rng(5);
  std::vector<Eigen::Isometry3d> truth;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    Eigen::Isometry3d Twc = Eigen::Isometry3d::Identity();
    Twc.translation() = Eigen::Vector3d(3 * std::cos(a), 3 * std::sin(a), 0.25);
    Twc.linear() = Eigen::AngleAxisd(a + M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    truth.push_back(Twc.inverse());
  }
  // Drifted estimates: each keyframe's pose from its predecessor's by a noisy, yaw-biased step.
  g.poses.push_back(truth[0]);
  for (int k = 1; k < n; ++k) {
    Vector6d noise;
    for (int c = 0; c < 6; ++c) noise[c] = rng.uniform(-1, 1) * (c < 3 ? 0.002 : 0.001);
    noise[5] += 0.05 * M_PI / 180;
    g.poses.push_back(expSE3(noise) * truth[std::size_t(k)] * truth[std::size_t(k - 1)].inverse() * g.poses.back());
  }
  // As loop_closing.cpp builds it: edges measured on the drifted poses, the loop edge on the truth.
  for (int k = 1; k < n; ++k)
    for (int back = 1; back <= 4 && k - back >= 0; ++back)
      g.edges.push_back({k, k - back, g.poses[std::size_t(k)] * g.poses[std::size_t(k - back)].inverse(), 1.0});
  g.edges.push_back({n - 1, 0, truth[std::size_t(n - 1)] * truth[0].inverse(), 1000.0});
  g.fixed.assign(std::size_t(n), 0);
  g.fixed[0] = 1;
  return g;
}

void BM_PoseGraphRing(benchmark::State& state) {
  const Graph g = ring(int(state.range(0)));
  PoseGraphReport rep;
  for (auto _ : state) {
    std::vector<Eigen::Isometry3d> poses = g.poses;
    rep = optimizePoseGraph(poses, g.edges, g.fixed);
    benchmark::DoNotOptimize(poses.data());
  }
  state.counters["edges"] = double(g.edges.size());
  state.counters["steps"] = rep.iterations;
  state.counters["cost_after"] = rep.cost_after;
}
BENCHMARK(BM_PoseGraphRing)->Arg(50)->Arg(150)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
