// One TEB control cycle (warm-started, as at the 20 Hz control rate) with a 50-pose band and 20
// obstacles (3 on the reference, 4 crossing it, 13 beside it), the car driven by each command.
// Each variant (Hessian, linear solver) drives the same 60-cycle course; BM_TebCourses drives the
// default planner on three courses of 100 cycles. A course's first (cold) cycle is not timed.
//   build/bench/local/bench_teb [--benchmark_filter=Courses] [--benchmark_repetitions=3]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <memory>
#include <numeric>

#include "lightnav/common/random.h"
#include "lightnav/local/teb_planner.h"

using namespace lightnav;
using namespace lightnav::local;

namespace {

constexpr double kControlPeriod = 0.05;  // s (20 Hz)
constexpr double kCorridor = 6.0;        // obstacles live in [car x - 1, car x + 5] (m)
constexpr int kPoses = 50;
constexpr int kObstacles = 20;
constexpr int kCycles = 60;            // per variant, on one course
constexpr int kCyclesPerCourse = 100;  // BM_TebCourses: on each of three courses
// The courses' seeds: 7, 8, 9 are the ones the planner's cycle was made fast on; BM_TebCarCourses
// drives 101, 102, 103, which no setting was tuned on.
constexpr std::uint64_t kTuningSeed = 7;
constexpr std::uint64_t kHeldOutSeed = 101;

// The bench world: a straight reference along +x and obstacles that are moved ahead by kCorridor
// once the car has passed them, so every cycle sees the same kind of problem.
struct Course {
  explicit Course(std::uint64_t seed) {
    Random rng(seed);
    for (int j = 0; j < kObstacles; ++j) {
      LocalObstacle o;
      const double x = 1.0 + kCorridor * j / kObstacles;
      if (j % 7 == 3) {  // on the reference
        o.center = {x, rng.uniform(-0.05, 0.05)};
        o.radius = rng.uniform(0.05, 0.1);
      } else if (j % 5 == 1) {  // crossing it slowly
        const double side = rng.uniform() < 0.5 ? -1 : 1;
        o.center = {x, side * rng.uniform(1.0, 1.5)};
        o.velocity = {0, -side * rng.uniform(0.05, 0.15)};
        o.radius = 0.05;
      } else {  // beside it
        const double side = rng.uniform() < 0.5 ? -1 : 1;
        o.center = {x, side * rng.uniform(0.9, 1.5)};
        o.radius = rng.uniform(0.05, 0.1);
      }
      obstacles.push_back(o);
    }
  }
  // Advances moving obstacles by dt and recycles those behind the car.
  void step(double dt, double carX) {
    for (auto& o : obstacles) {
      o.center = o.center + o.velocity * dt;
      if (std::abs(o.center.y) > 1.6) o.velocity = o.velocity * -1.0;
      if (o.center.x < carX - 1.0) o.center.x += kCorridor;
    }
  }
  std::vector<LocalObstacle> obstacles;
};

// CPU time of the calling thread (ms).
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

TebOptions benchOptions() {
  TebOptions o;
  o.dt_ref = 0.1;
  o.dt_hysteresis = 0.03;
  o.min_samples = o.max_samples = kPoses;
  o.max_global_plan_lookahead_dist = 2.4;
  return o;
}

// The car on a bench course, driven by the planner's commands (unicycle), the obstacles moving too.
class BenchDrive {
 public:
  BenchDrive(const TebOptions& options, std::uint64_t seed) : planner_(options), course_(seed) {
    for (double s = -1; s <= 100; s += 0.1) p_.reference.push_back({s, 0, 0});
    p_.vehicle.v_max = 0.5;
    p_.vehicle.omega_max = 1.0;
    p_.clearance = 0.25;
    p_.obstacles = course_.obstacles;
    drive(planner_.plan(p_));  // the cold first cycle is not timed
    startX_ = p_.start.x;
  }
  bool atEnd() const { return p_.start.x > 90; }
  LocalPlan plan() { return planner_.plan(p_); }
  void drive(const LocalPlan& plan) {
    p_.start.x += plan.v * std::cos(p_.start.theta) * kControlPeriod;
    p_.start.y += plan.v * std::sin(p_.start.theta) * kControlPeriod;
    p_.start.theta = wrapToPi(p_.start.theta + plan.omega * kControlPeriod);
    p_.v = plan.v;
    p_.omega = plan.omega;
    course_.step(kControlPeriod, p_.start.x);
    p_.obstacles = course_.obstacles;
  }
  double driven() const { return p_.start.x - startX_; }

 private:
  TebPlanner planner_;
  Course course_;
  LocalProblem p_;
  double startX_ = 0;
};

// What the timed cycles measured, reported as the benchmark's counters.
struct CycleStats {
  std::vector<double> cycleMs;
  int ok = 0, iterations = 0;
  std::size_t poses = 0;  // summed over the cycles
  double duration = 0, driven = 0;

  void add(const LocalPlan& plan, double ms) {
    cycleMs.push_back(ms);
    iterations += plan.iterations;
    poses += plan.poses.size();
    if (plan.ok()) {
      ++ok;
      duration += std::accumulate(plan.dt.begin(), plan.dt.end(), 0.0);
    }
  }
  void report(benchmark::State& state) {
    const double cycles = double(cycleMs.size());
    state.counters["ok_fraction"] = ok / cycles;
    state.counters["iterations"] = iterations / cycles;
    state.counters["poses"] = double(poses) / cycles;  // the bands' mean size
    // The target is on the median cycle; a few cycles (a new obstacle, a retry) cost several times more.
    std::sort(cycleMs.begin(), cycleMs.end());
    state.counters["median_cpu_ms"] = cycleMs[cycleMs.size() / 2];
    state.counters["p90_cpu_ms"] = cycleMs[cycleMs.size() * 9 / 10];
    // The bands' quality, so that a faster variant is not a worse one: the distance the car drove in
    // the timed cycles (m) and the mean duration of an Ok band (s).
    state.counters["driven_m"] = driven;
    state.counters["band_s"] = ok ? duration / ok : 0.0;
  }
};

// One timed cycle per benchmark iteration, each drive `cyclesPerCourse` cycles long on its own
// course (seeds firstSeed, firstSeed + 1, ...).
void runCourses(benchmark::State& state, const TebOptions& options, int cyclesPerCourse,
                std::uint64_t firstSeed = kTuningSeed) {
  CycleStats stats;
  std::unique_ptr<BenchDrive> drive;
  std::uint64_t seed = firstSeed;
  int cycle = 0;
  for (auto _ : state) {
    if (cycle++ % cyclesPerCourse == 0) {
      state.PauseTiming();
      if (drive) stats.driven += drive->driven();
      drive = std::make_unique<BenchDrive>(options, seed++);
      state.ResumeTiming();
    }
    if (drive->atEnd()) state.SkipWithError("the car reached the end of the bench reference");
    const double before = threadCpuMs();
    const LocalPlan plan = drive->plan();
    stats.add(plan, threadCpuMs() - before);
    drive->drive(plan);
  }
  if (drive) stats.driven += drive->driven();
  stats.report(state);
}

// A fixed number of cycles (3 s of driving) on one course, so every variant solves the same
// problems: the course changes as the car drives, and so does the cycle's cost.
void BM_TebCycle(benchmark::State& state, bool exactHessian, const char* linearSolver) {
  TebOptions options = benchOptions();
  options.exact_hessian = exactHessian;
  options.linear_solver = linearSolver;
  runCourses(state, options, kCycles);
}

// The default planner on three courses of 100 cycles each: one course's 60 cycles are a small
// sample (a different rounding changes the course, and with it the median by 20 %).
void BM_TebCourses(benchmark::State& state) { runCourses(state, benchOptions(), kCyclesPerCourse); }

// The planner as the car runs it (TebOptions' defaults: dt_ref 0.3 s, 2 m look-ahead, bands of about
// 15 poses; TebController sets nothing of the band's size) on held-out courses, with the
// reference-following term off (the default) and on (weight_viapoint 10).
void BM_TebCarCourses(benchmark::State& state, double weightViapoint) {
  TebOptions options;
  options.weight_viapoint = weightViapoint;
  runCourses(state, options, kCyclesPerCourse, kHeldOutSeed);
}

}  // namespace

BENCHMARK_CAPTURE(BM_TebCycle, exact_hessian_ldl, true, "ldl")->Iterations(kCycles)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TebCycle, exact_hessian_mumps, true, "mumps")->Iterations(kCycles)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TebCycle, limited_memory_ldl, false, "ldl")->Iterations(kCycles)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TebCycle, limited_memory_mumps, false, "mumps")->Iterations(kCycles)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TebCourses)->Iterations(3 * kCyclesPerCourse)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TebCarCourses, reference_off, 0.0)->Iterations(3 * kCyclesPerCourse)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TebCarCourses, reference_on, 10.0)->Iterations(3 * kCyclesPerCourse)->Unit(benchmark::kMillisecond);
