#include "lightnav/local/teb_nlp.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "second_order.h"

namespace lightnav::local {
namespace {

constexpr double kInf = 2e19;  // Ipopt's default nlp_upper_bound_inf is 1e19
// Segment lengths are sqrt(dx^2 + dy^2 + eps^2): smooth where the car stands still; the velocity
// this adds is at most eps / dt_min (5e-5 m/s with the default dt_min).
constexpr double kLengthEps = 1e-6;

// A function of a few variables with its gradient (duplicates merged), for the element functions.
struct Small {
  double value = 0;
  int n = 0;
  int var[10];
  double d[10];
  void add(int v, double c) {
    for (int i = 0; i < n; ++i)
      if (var[i] == v) {
        d[i] += c;
        return;
      }
    var[n] = v;
    d[n++] = c;
  }
};

// ca * a + cb * b, value and gradient.
Small combine(const Small& a, double ca, const Small& b, double cb) {
  Small r;
  r.value = ca * a.value + cb * b.value;
  for (int i = 0; i < a.n; ++i) r.add(a.var[i], ca * a.d[i]);
  for (int i = 0; i < b.n; ++i) r.add(b.var[i], cb * b.d[i]);
  return r;
}

}  // namespace

// A row's value and gradient; the gradient may be long (a moving obstacle couples all earlier dts).
struct TebNlp::Term {
  double value = 0;
  std::vector<int> var;
  std::vector<double> d;
  void clear() {
    value = 0;
    var.clear();
    d.clear();
  }
  void push(int v, double c) {
    var.push_back(v);
    d.push_back(c);
  }
  void assign(const Small& s) {
    value = s.value;
    for (int i = 0; i < s.n; ++i) push(s.var[i], s.d[i]);
  }
};

namespace {

// Element functions of segment k of the band in x (n poses; dt_k at 3n + k).
struct Elements {
  const double* x;
  int n;
  int px(int i) const { return 3 * i; }
  int py(int i) const { return 3 * i + 1; }
  int pth(int i) const { return 3 * i + 2; }
  int pdt(int k) const { return 3 * n + k; }
  double dt(int k) const { return x[pdt(k)]; }

  // |p_k+1 - p_k|
  Small length(int k) const {
    const double dx = x[px(k + 1)] - x[px(k)], dy = x[py(k + 1)] - x[py(k)];
    const double len = std::sqrt(dx * dx + dy * dy + kLengthEps * kLengthEps);
    Small s;
    s.value = len;
    s.add(px(k), -dx / len);
    s.add(py(k), -dy / len);
    s.add(px(k + 1), dx / len);
    s.add(py(k + 1), dy / len);
    return s;
  }
  // v_k = |p_k+1 - p_k| / dt_k
  Small velocity(int k) const {
    const double t = dt(k);
    Small s = combine(length(k), 1 / t, Small{}, 0);
    s.add(pdt(k), -s.value / t);
    return s;
  }
  // omega_k = (th_k+1 - th_k) / dt_k
  Small angularVelocity(int k) const {
    const double dth = x[pth(k + 1)] - x[pth(k)], t = dt(k);
    Small s;
    s.value = dth / t;
    s.add(pth(k), -1 / t);
    s.add(pth(k + 1), 1 / t);
    s.add(pdt(k), -dth / (t * t));
    return s;
  }
  // 2 (w_k+1 - w_k) / (dt_k + dt_k+1) for w = velocity or angular velocity
  template <class Rate>
  Small acceleration(int k, Rate rate) const {
    const Small w0 = rate(k), w1 = rate(k + 1);
    const double T = dt(k) + dt(k + 1);
    Small s = combine(w1, 2 / T, w0, -2 / T);
    const double dT = -s.value / T;
    s.add(pdt(k), dT);
    s.add(pdt(k + 1), dT);
    return s;
  }
  // (w_0 - w_start) / dt_0
  template <class Rate>
  Small accelerationFrom(double start, Rate rate) const {
    Small w0 = rate(0);
    const double t = dt(0);
    Small s = combine(w0, 1 / t, Small{}, 0);
    s.value = (w0.value - start) / t;
    s.add(pdt(0), -s.value / t);
    return s;
  }
  // (0 - w_last) / dt_last
  template <class Rate>
  Small accelerationToRest(Rate rate) const {
    const int k = n - 2;
    Small wl = rate(k);
    const double t = dt(k);
    Small s = combine(wl, -1 / t, Small{}, 0);
    s.add(pdt(k), -s.value / t);
    return s;
  }
};

}  // namespace

TebNlp::TebNlp(TebNlpSetup setup, const TebBand& initial) : s_(std::move(setup)) {
  poses_ = int(initial.poses.size());
  x0_.assign(std::size_t(variables()), 0.0);
  for (int i = 0; i < poses_; ++i) {
    x0_[std::size_t(3 * i)] = initial.poses[std::size_t(i)].x;
    x0_[std::size_t(3 * i + 1)] = initial.poses[std::size_t(i)].y;
    x0_[std::size_t(3 * i + 2)] = initial.poses[std::size_t(i)].theta;
  }
  double time = 0;
  for (int k = 0; k + 1 < poses_; ++k) {
    x0_[std::size_t(dtIndex(k))] = initial.dt[std::size_t(k)];
    time += initial.dt[std::size_t(k)];
    x0_[std::size_t(timeIndex(k + 1))] = time;
  }

  crossPoint_.resize(std::size_t(poses_));
  crossNormal_.resize(std::size_t(poses_));
  for (int i = 0; i < poses_; ++i) {
    const PolylinePoint c = closestOnPolyline(s_.reference, initial.poses[std::size_t(i)].position());
    crossPoint_[std::size_t(i)] = c.point;
    crossNormal_[std::size_t(i)] = {-c.tangent.y, c.tangent.x};
  }

  for (int k = 0; k + 1 < poses_; ++k) {
    rows_.push_back({Kind::Kinematics, k, -1, 0, 0, 0});
    rows_.push_back({Kind::Forward, k, -1, 0, 0, 0});
    rows_.push_back({Kind::Separation, k, -1, 0, 0, 0});
    rows_.push_back({Kind::Velocity, k, -1, 0, 0, 0});
    rows_.push_back({Kind::AngularVelocity, k, -1, 0, 0, 0});
    rows_.push_back({Kind::Time, k, -1, 0, 0, 0});
  }
  rows_.push_back({Kind::AccelerationStart, 0, -1, 0, 0, 0});
  rows_.push_back({Kind::AngularAccelerationStart, 0, -1, 0, 0, 0});
  for (int k = 0; k + 2 < poses_; ++k) {
    rows_.push_back({Kind::Acceleration, k, -1, 0, 0, 0});
    rows_.push_back({Kind::AngularAcceleration, k, -1, 0, 0, 0});
  }
  if (s_.end_at_rest) {
    rows_.push_back({Kind::AccelerationEnd, poses_ - 2, -1, 0, 0, 0});
    rows_.push_back({Kind::AngularAccelerationEnd, poses_ - 2, -1, 0, 0, 0});
  }
  for (const auto& [pose, obstacle] : s_.pairs) rows_.push_back({Kind::Obstacle, pose, obstacle, 0, 0, 0});
  for (const auto& [pose, wall] : s_.wall_pairs) rows_.push_back({Kind::Wall, pose, wall, 0, 0, 0});

  // The sparsity pattern depends on indices only: one evaluation at x0 sizes every row.
  Term t;
  nonZeros_ = 0;
  for (auto& r : rows_) {
    evalRow(r, x0_.data(), t);
    r.offset = nonZeros_;
    r.count = int(t.var.size());
    nonZeros_ += r.count;
  }
  buildHessianStructure();
}

double TebNlp::crossTrack(int i, const double* x) const {
  const Vec2 p{x[3 * i], x[3 * i + 1]};
  return crossNormal_[std::size_t(i)].dot(p - crossPoint_[std::size_t(i)]);
}

double TebNlp::crossTimeShare(int i, const double* x) const {
  return 0.5 * (x[dtIndex(i - 1)] + x[dtIndex(i)]) / s_.options.dt_ref;
}

namespace {

// Where an acceleration row's intervals sit among its local variables (localVariables()), and the
// share of the row's time each carries: the two intervals around its pose half each, or the first
// or the last interval whole.
struct IntervalShare {
  int local[2];
  int count;
  double share;
};

IntervalShare intervalShare(TebNlp::Kind kind) {
  using K = TebNlp::Kind;
  switch (kind) {
    case K::Acceleration: return {{6, 7}, 2, 0.5};
    case K::AngularAcceleration: return {{3, 4}, 2, 0.5};
    case K::AccelerationStart:
    case K::AccelerationEnd: return {{4, -1}, 1, 1.0};
    default: return {{2, -1}, 1, 1.0};  // the angular start and end rows
  }
}

}  // namespace

double TebNlp::timeShare(const Row& r, const double* x, int* dts, double* shares) const {
  int vars[kMaxLocal] = {};
  localVariables(r, vars);
  const IntervalShare s = intervalShare(r.kind);
  const double inv = 1 / s_.options.dt_ref;
  double sum = 0;
  for (int j = 0; j < 2; ++j) {
    dts[j] = j < s.count ? vars[s.local[j]] : -1;
    if (dts[j] < 0) continue;
    shares[j] = s.share * inv;
    sum += x[dts[j]];
  }
  return s.share * sum * inv;
}

SecondOrder TebNlp::timeShare(const Row& r, const SecondOrder* local) const {
  const IntervalShare s = intervalShare(r.kind);
  const SecondOrder sum = s.count == 2 ? local[s.local[0]] + local[s.local[1]] : local[s.local[0]];
  const double inv = 1 / s_.options.dt_ref;
  return (s.share * inv) * sum;
}

void TebNlp::evalRow(const Row& r, const double* x, Term& t) const {
  t.clear();
  const Elements e{x, poses_};
  const int k = r.k;
  auto velocity = [&](int j) { return e.velocity(j); };
  auto angular = [&](int j) { return e.angularVelocity(j); };
  switch (r.kind) {
    case Kind::Kinematics: {
      const double c0 = std::cos(x[e.pth(k)]), s0 = std::sin(x[e.pth(k)]);
      const double c1 = std::cos(x[e.pth(k + 1)]), s1 = std::sin(x[e.pth(k + 1)]);
      const double dx = x[e.px(k + 1)] - x[e.px(k)], dy = x[e.py(k + 1)] - x[e.py(k)];
      t.value = (c0 + c1) * dy - (s0 + s1) * dx;
      t.push(e.px(k), s0 + s1);
      t.push(e.py(k), -(c0 + c1));
      t.push(e.pth(k), -s0 * dy - c0 * dx);
      t.push(e.px(k + 1), -(s0 + s1));
      t.push(e.py(k + 1), c0 + c1);
      t.push(e.pth(k + 1), -s1 * dy - c1 * dx);
      return;
    }
    case Kind::Forward: {
      const double c0 = std::cos(x[e.pth(k)]), s0 = std::sin(x[e.pth(k)]);
      const double dx = x[e.px(k + 1)] - x[e.px(k)], dy = x[e.py(k + 1)] - x[e.py(k)];
      t.value = c0 * dx + s0 * dy;
      t.push(e.px(k), -c0);
      t.push(e.py(k), -s0);
      t.push(e.pth(k), -s0 * dx + c0 * dy);
      t.push(e.px(k + 1), c0);
      t.push(e.py(k + 1), s0);
      return;
    }
    case Kind::Separation: t.assign(e.length(k)); return;
    case Kind::Velocity: t.assign(e.velocity(k)); return;
    case Kind::AngularVelocity: t.assign(e.angularVelocity(k)); return;
    case Kind::AccelerationStart: t.assign(e.accelerationFrom(s_.v_start, velocity)); return;
    case Kind::Acceleration: t.assign(e.acceleration(k, velocity)); return;
    case Kind::AccelerationEnd: t.assign(e.accelerationToRest(velocity)); return;
    case Kind::AngularAccelerationStart: t.assign(e.accelerationFrom(s_.omega_start, angular)); return;
    case Kind::AngularAcceleration: t.assign(e.acceleration(k, angular)); return;
    case Kind::AngularAccelerationEnd: t.assign(e.accelerationToRest(angular)); return;
    case Kind::Time:
      t.value = x[timeIndex(k + 1)] - x[timeIndex(k)] - x[dtIndex(k)];
      t.push(timeIndex(k), -1);
      t.push(timeIndex(k + 1), 1);
      t.push(dtIndex(k), -1);
      return;
    case Kind::Obstacle: {
      const LocalObstacle& o = s_.obstacles[std::size_t(r.obstacle)];
      // distance to the predicted centre minus the radius's growth: >= radius + clearance
      const double time = x[timeIndex(k)];
      const Vec2 c = o.centerAt(time);
      const double ex = x[e.px(k)] - c.x, ey = x[e.py(k)] - c.y;
      const double dist = std::sqrt(ex * ex + ey * ey + kLengthEps * kLengthEps);
      t.value = dist - o.growth * time;
      t.push(e.px(k), ex / dist);
      t.push(e.py(k), ey / dist);
      if (o.changesWithTime()) t.push(timeIndex(k), -(ex * o.velocity.x + ey * o.velocity.y) / dist - o.growth);
      return;
    }
    case Kind::Wall: {
      const LocalWall& w = s_.walls[std::size_t(r.obstacle)];
      t.value = w.distance({x[e.px(k)], x[e.py(k)]});
      t.push(e.px(k), w.normal.x);
      t.push(e.py(k), w.normal.y);
      return;
    }
  }
}

int TebNlp::localVariables(const Row& r, int* v) const {
  const int k = r.k;
  auto pose = [&](int at, int i, bool heading) {
    v[at] = 3 * i;
    v[at + 1] = 3 * i + 1;
    if (heading) v[at + 2] = 3 * i + 2;
  };
  switch (r.kind) {
    case Kind::Kinematics: pose(0, k, true); pose(3, k + 1, true); return 6;
    case Kind::Forward: pose(0, k, true); pose(3, k + 1, false); return 5;
    case Kind::Separation: pose(0, k, false); pose(2, k + 1, false); return 4;
    case Kind::Velocity:
    case Kind::AccelerationStart:
    case Kind::AccelerationEnd: pose(0, k, false); pose(2, k + 1, false); v[4] = dtIndex(k); return 5;
    case Kind::Acceleration:
      pose(0, k, false); pose(2, k + 1, false); pose(4, k + 2, false);
      v[6] = dtIndex(k);
      v[7] = dtIndex(k + 1);
      return 8;
    case Kind::AngularVelocity:
    case Kind::AngularAccelerationStart:
    case Kind::AngularAccelerationEnd: v[0] = 3 * k + 2; v[1] = 3 * k + 5; v[2] = dtIndex(k); return 3;
    case Kind::AngularAcceleration:
      v[0] = 3 * k + 2; v[1] = 3 * k + 5; v[2] = 3 * k + 8; v[3] = dtIndex(k); v[4] = dtIndex(k + 1);
      return 5;
    case Kind::Time:
    case Kind::Wall: return 0;  // linear
    case Kind::Obstacle: {
      const LocalObstacle& o = s_.obstacles[std::size_t(r.obstacle)];
      pose(0, k, false);
      if (!o.changesWithTime()) return 2;
      v[2] = timeIndex(k);
      return 3;
    }
  }
  return 0;
}

namespace {

// Row functions on SecondOrder arguments in localVariables' order: value, gradient and Hessian.
SecondOrder rowFunction(TebNlp::Kind kind, int n, const SecondOrder* a, double vStart, double omegaStart,
                        const LocalObstacle* obstacle) {
  using K = TebNlp::Kind;
  auto length = [&](int i0) {  // |p1 - p0| of positions at a[i0..i0+3]
    const SecondOrder dx = a[i0 + 2] - a[i0], dy = a[i0 + 3] - a[i0 + 1];
    return sqrt(dx * dx + dy * dy + SecondOrder::constant(n, kLengthEps * kLengthEps));
  };
  switch (kind) {
    case K::Kinematics: {
      const SecondOrder dx = a[3] - a[0], dy = a[4] - a[1];
      return (cos(a[2]) + cos(a[5])) * dy - (sin(a[2]) + sin(a[5])) * dx;
    }
    case K::Forward: return cos(a[2]) * (a[3] - a[0]) + sin(a[2]) * (a[4] - a[1]);
    case K::Separation: return length(0);
    case K::Velocity: return length(0) / a[4];
    case K::AccelerationStart: return (length(0) / a[4] - vStart) / a[4];
    case K::AccelerationEnd: return (-1.0) * (length(0) / (a[4] * a[4]));
    case K::Acceleration: {
      // positions p_k, p_k+1, p_k+2 at a[0..5]; the second segment's length from a[2..5]
      const SecondOrder v0 = length(0) / a[6], v1 = length(2) / a[7];
      return 2.0 * ((v1 - v0) / (a[6] + a[7]));
    }
    case K::AngularVelocity: return (a[1] - a[0]) / a[2];
    case K::AngularAccelerationStart: return ((a[1] - a[0]) / a[2] - omegaStart) / a[2];
    case K::AngularAccelerationEnd: return (-1.0) * ((a[1] - a[0]) / (a[2] * a[2]));
    case K::AngularAcceleration: {
      const SecondOrder w0 = (a[1] - a[0]) / a[3], w1 = (a[2] - a[1]) / a[4];
      return 2.0 * ((w1 - w0) / (a[3] + a[4]));
    }
    case K::Obstacle: {
      const LocalObstacle& o = *obstacle;
      SecondOrder ex = a[0] - o.center.x, ey = a[1] - o.center.y;
      if (n == 3) {
        ex = ex - o.velocity.x * a[2];
        ey = ey - o.velocity.y * a[2];
      }
      SecondOrder dist = sqrt(ex * ex + ey * ey + SecondOrder::constant(n, kLengthEps * kLengthEps));
      if (n == 3) dist = dist - o.growth * a[2];
      return dist;
    }
    case K::Time:
    case K::Wall: break;
  }
  return SecondOrder::constant(n, 0);
}

// The objective's weight on the square of a row's value: the smoothness terms on accelerations, 0 for
// every other row.
double squareWeight(TebNlp::Kind k, const TebOptions& o) {
  using K = TebNlp::Kind;
  if (k == K::AccelerationStart || k == K::Acceleration || k == K::AccelerationEnd) return o.weight_acc_lim_x;
  if (k == K::AngularAccelerationStart || k == K::AngularAcceleration || k == K::AngularAccelerationEnd)
    return o.weight_acc_lim_theta;
  return 0;
}

}  // namespace

void TebNlp::buildHessianStructure() {
  // Per Hessian row, its (column, slot) pairs: a variable meets a few dozen others at most, and a
  // dense table of all pairs (n^2 entries, 240 KB for 50 poses) cost more to clear than the search.
  std::vector<std::vector<std::pair<int, int>>> slots(static_cast<std::size_t>(variables()));
  auto slot = [&](int i, int j) {
    if (i < j) std::swap(i, j);
    auto& row = slots[std::size_t(i)];
    for (const auto& [col, s] : row)
      if (col == j) return s;
    const int s = int(hessianRows_.size());
    row.push_back({j, s});
    hessianRows_.push_back(i);
    hessianCols_.push_back(j);
    return s;
  };
  poseSlots_.assign(std::size_t(poses_), {0, 0, 0});
  for (int i = 1; i + 1 < poses_; ++i)
    poseSlots_[std::size_t(i)] = {slot(3 * i, 3 * i), slot(3 * i + 1, 3 * i), slot(3 * i + 1, 3 * i + 1)};
  crossSlots_.assign(std::size_t(poses_), {0, 0, 0, 0});
  for (int i = 1; i + 1 < poses_; ++i)
    crossSlots_[std::size_t(i)] = {slot(dtIndex(i - 1), 3 * i), slot(dtIndex(i - 1), 3 * i + 1),
                                   slot(dtIndex(i), 3 * i), slot(dtIndex(i), 3 * i + 1)};
  for (int k = 0; k + 1 < poses_; ++k) dtSlots_.push_back(slot(dtIndex(k), dtIndex(k)));
  int vars[kMaxLocal];
  for (auto& r : rows_) {
    r.hessian = int(rowHessianSlots_.size());
    const int n = localVariables(r, vars);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b <= a; ++b) rowHessianSlots_.push_back(slot(vars[a], vars[b]));
  }
}

void TebNlp::hessianStructure(int* rows, int* cols) const {
  std::copy(hessianRows_.begin(), hessianRows_.end(), rows);
  std::copy(hessianCols_.begin(), hessianCols_.end(), cols);
}

SecondOrder TebNlp::rowSecondOrder(const Row& r, const SecondOrder* local) const {
  const LocalObstacle* o = r.kind == Kind::Obstacle ? &s_.obstacles[std::size_t(r.obstacle)] : nullptr;
  return rowFunction(r.kind, local[0].n, local, s_.v_start, s_.omega_start, o);
}

void TebNlp::hessianValues(const double* x, double sigma, const double* lambda, double* values) const {
  const TebOptions& o = s_.options;
  std::fill(values, values + hessianNonZeros(), 0.0);
  for (int i = 1; i + 1 < poses_; ++i) {  // the cross-track term w c^2 tau: 2 w tau nu nu' and 2 w c nu tau'
    const Vec2 nu = crossNormal_[std::size_t(i)];
    const double c = crossTrack(i, x);
    const double tau = crossTimeShare(i, x);
    const double w = sigma * o.weight_viapoint;
    const auto& ps = poseSlots_[std::size_t(i)];
    values[ps[0]] += 2 * w * tau * nu.x * nu.x;
    values[ps[1]] += 2 * w * tau * nu.y * nu.x;
    values[ps[2]] += 2 * w * tau * nu.y * nu.y;
    const double mixed = 2 * w * c * 0.5 / s_.options.dt_ref;  // d tau / d dt = 1 / (2 dt_ref)
    const auto& cs = crossSlots_[std::size_t(i)];
    values[cs[0]] += mixed * nu.x;
    values[cs[1]] += mixed * nu.y;
    values[cs[2]] += mixed * nu.x;
    values[cs[3]] += mixed * nu.y;
  }
  for (int k = 0; k + 1 < poses_; ++k) values[dtSlots_[std::size_t(k)]] += 2 * sigma * o.weight_dt_ref;
  int vars[kMaxLocal];
  SecondOrder a[kMaxLocal];
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const int n = localVariables(row, vars);
    if (n == 0) continue;
    for (int i = 0; i < n; ++i) a[i] = SecondOrder::variable(n, i, x[vars[i]]);
    const SecondOrder f = rowSecondOrder(row, a);
    const int* slots = &rowHessianSlots_[std::size_t(row.hessian)];
    const double w = sigma * squareWeight(row.kind, o);
    int q = 0;
    if (w == 0) {
      for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j, ++q) values[slots[q]] += lambda[r] * f.h[i][j];
      continue;
    }
    // Accelerations also enter the objective as w f^2 tau, tau their time share (linear in the
    // row's own intervals, which are among its local variables).
    const SecondOrder objective = f * f * timeShare(row, a);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j, ++q) values[slots[q]] += lambda[r] * f.h[i][j] + w * objective.h[i][j];
  }
}

void TebNlp::bounds(double* xl, double* xu, double* gl, double* gu) const {
  for (int i = 0; i < poses_; ++i)
    for (int c = 0; c < 3; ++c) {
      const int v = 3 * i + c;
      // s_0 entirely and the end's position are fixed; the end's heading is free.
      const bool fixed = i == 0 || (i == poses_ - 1 && c < 2);
      xl[v] = fixed ? x0_[std::size_t(v)] : -kInf;
      xu[v] = fixed ? x0_[std::size_t(v)] : kInf;
    }
  for (int k = 0; k + 1 < poses_; ++k) {
    xl[dtIndex(k)] = s_.options.dt_min;
    xu[dtIndex(k)] = s_.options.dt_max;
  }
  for (int i = 0; i < poses_; ++i) {
    xl[timeIndex(i)] = i == 0 ? 0.0 : -kInf;
    xu[timeIndex(i)] = i == 0 ? 0.0 : kInf;
  }
  const TebOptions& o = s_.options;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    double lo = -kInf, hi = kInf;
    switch (rows_[r].kind) {
      case Kind::Kinematics:
      case Kind::Time: lo = hi = 0; break;
      case Kind::Forward: lo = 0; break;
      case Kind::Separation: hi = o.max_pose_separation; break;
      case Kind::Velocity: hi = s_.v_max; break;
      case Kind::AngularVelocity: lo = -s_.omega_max; hi = s_.omega_max; break;
      case Kind::AccelerationStart:
      case Kind::Acceleration:
      case Kind::AccelerationEnd: lo = -o.acc_lim_x; hi = o.acc_lim_x; break;
      case Kind::AngularAccelerationStart:
      case Kind::AngularAcceleration:
      case Kind::AngularAccelerationEnd: lo = -o.acc_lim_theta; hi = o.acc_lim_theta; break;
      case Kind::Obstacle: lo = s_.obstacles[std::size_t(rows_[r].obstacle)].radius + s_.clearance; break;
      case Kind::Wall: lo = s_.clearance; break;
    }
    gl[r] = lo;
    gu[r] = hi;
  }
}

double TebNlp::objective(const double* x) const {
  const TebOptions& o = s_.options;
  const Elements e{x, poses_};
  double f = 0;
  for (int k = 0; k + 1 < poses_; ++k) {
    const double off = e.dt(k) - o.dt_ref;
    f += o.weight_optimaltime * e.dt(k) + o.weight_dt_ref * off * off;
  }
  for (int i = 1; i + 1 < poses_; ++i) {
    const double c = crossTrack(i, x);
    f += o.weight_viapoint * c * c * crossTimeShare(i, x);
  }
  Term t;
  int dts[2];
  double shares[2];
  for (const auto& r : rows_) {
    const double w = squareWeight(r.kind, o);
    if (w == 0) continue;
    evalRow(r, x, t);
    f += w * t.value * t.value * timeShare(r, x, dts, shares);
  }
  return f;
}

void TebNlp::objectiveGradient(const double* x, double* grad) const {
  const TebOptions& o = s_.options;
  const Elements e{x, poses_};
  std::fill(grad, grad + variables(), 0.0);
  for (int k = 0; k + 1 < poses_; ++k) grad[e.pdt(k)] += o.weight_optimaltime + 2 * o.weight_dt_ref * (e.dt(k) - o.dt_ref);
  for (int i = 1; i + 1 < poses_; ++i) {
    const Vec2 nu = crossNormal_[std::size_t(i)];
    const double c = crossTrack(i, x);
    const double tau = crossTimeShare(i, x);
    grad[e.px(i)] += 2 * o.weight_viapoint * c * tau * nu.x;
    grad[e.py(i)] += 2 * o.weight_viapoint * c * tau * nu.y;
    const double dTau = o.weight_viapoint * c * c * 0.5 / o.dt_ref;
    grad[e.pdt(i - 1)] += dTau;
    grad[e.pdt(i)] += dTau;
  }
  Term t;
  int dts[2];
  double shares[2];
  for (const auto& r : rows_) {
    const double w = squareWeight(r.kind, o);
    if (w == 0) continue;
    evalRow(r, x, t);
    const double tau = timeShare(r, x, dts, shares);
    for (std::size_t j = 0; j < t.var.size(); ++j) grad[t.var[j]] += 2 * w * t.value * tau * t.d[j];
    for (int j = 0; j < 2 && dts[j] >= 0; ++j) grad[dts[j]] += w * t.value * t.value * shares[j];
  }
}

void TebNlp::constraintValues(const double* x, double* g) const {
  Term t;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    evalRow(rows_[r], x, t);
    g[r] = t.value;
  }
}

void TebNlp::jacobianStructure(int* rows, int* cols) const {
  Term t;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    evalRow(rows_[r], x0_.data(), t);
    for (std::size_t j = 0; j < t.var.size(); ++j) {
      rows[rows_[r].offset + int(j)] = int(r);
      cols[rows_[r].offset + int(j)] = t.var[j];
    }
  }
}

void TebNlp::jacobianValues(const double* x, double* values) const {
  Term t;
  for (const auto& r : rows_) {
    evalRow(r, x, t);
    std::copy(t.d.begin(), t.d.end(), values + r.offset);
  }
}

int TebNlp::previousVariable(int v, const std::vector<int>& origin, int poses) const {
  if (v < 3 * poses_) {
    const int i = origin[std::size_t(v / 3)];
    return i >= 0 ? 3 * i + v % 3 : -1;
  }
  if (v < 4 * poses_ - 1) {
    const int k = origin[std::size_t(v - 3 * poses_)];
    return k >= 0 && k + 1 < poses ? 3 * poses + k : -1;
  }
  const int i = origin[std::size_t(v - (4 * poses_ - 1))];
  return i >= 0 ? 4 * poses - 1 + i : -1;
}

TebBand TebNlp::band(const double* x) const {
  TebBand b;
  for (int i = 0; i < poses_; ++i) b.poses.push_back({x[3 * i], x[3 * i + 1], x[3 * i + 2]});
  for (int k = 0; k + 1 < poses_; ++k) b.dt.push_back(x[dtIndex(k)]);
  return b;
}

double TebNlp::maxViolation(const double* g, int* worstRow) const {
  std::vector<double> xl(static_cast<std::size_t>(variables())), xu(xl.size()), gl(rows_.size()), gu(rows_.size());
  bounds(xl.data(), xu.data(), gl.data(), gu.data());
  double worst = 0;
  if (worstRow) *worstRow = -1;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const double v = std::max(gl[r] - g[r], g[r] - gu[r]);
    if (v > worst) {
      worst = v;
      if (worstRow) *worstRow = int(r);
    }
  }
  return worst;
}

}  // namespace lightnav::local
