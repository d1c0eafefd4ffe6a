#pragma once
// The TEB as a sparse nonlinear program, independent of the solver (the Ipopt adapter lives in
// src/teb_planner.cpp). Public so tests can check its derivatives against finite differences.
//
// Variables, for a band of n poses: x_i, y_i, theta_i of every pose (index 3i..3i+2), dt_k (index
// 3n + k) and the arrival times T_i (index 4n - 1 + i; T_0 = 0). s_0 and the end's position are fixed
// through equal bounds; the end's heading is free. The times T_i are variables, tied by
// T_k+1 = T_k + dt_k, so a moving obstacle's constraint at pose i reads x_i, y_i, T_i only and the
// Jacobian and Hessian stay banded (with t_i = sum_{k<i} dt_k substituted they would be dense in dt).
// Objective:
//   weight_optimaltime sum dt_k + weight_dt_ref sum (dt_k - dt_ref)^2
//   + weight_viapoint sum_{0<i<n-1} (nu_i . (p_i - q_i))^2 tau_i   (cross-track distance to the
//     reference's tangent at q_i, the reference point nearest to pose i of the initial band)
//   + weight_acc_lim_x sum a_k^2 tau_k + weight_acc_lim_theta sum alpha_k^2 tau_k
//   with the time shares tau_i = (dt_i-1 + dt_i) / (2 dt_ref) (tau_k likewise over the intervals
//   around pose k+1; the first and last acceleration dt / dt_ref): the sums then behave like
//   integrals over the band's time, and are unchanged on a band of even intervals dt_ref.
// Constraints (hard), per segment k: kinematics (cos th_k + cos th_k+1) dy - (sin th_k + sin th_k+1) dx = 0,
// forward driving cos th_k dx + sin th_k dy >= 0, |dp| <= max_pose_separation, v_k = |dp|/dt_k <= v_max,
// |dth/dt_k| <= omega_max, T_k+1 - T_k - dt_k = 0; per pair of segments |a_k| <= acc_lim_x,
// |alpha_k| <= acc_lim_theta with a_k = 2 (v_k+1 - v_k) / (dt_k + dt_k+1), the first against the start
// speeds, the last against rest when the band ends at the goal; per (pose, obstacle) pair
// |p_i - c_j - u_j T_i| >= r_j + clearance; per (pose, wall) pair n_w . p_i - offset_w >= clearance.
#include <array>
#include <utility>
#include <vector>

#include "lightnav/local/local_problem.h"
#include "lightnav/local/teb_band.h"
#include "lightnav/local/teb_options.h"

namespace lightnav::local {

struct SecondOrder;  // src/second_order.h

// Everything the program needs besides the initial band.
struct TebNlpSetup {
  TebOptions options;
  double v_max = 0.5, omega_max = 1.0;       // (m/s, rad/s)
  double v_start = 0, omega_start = 0;       // the car's speeds now, within the limits (m/s, rad/s)
  bool end_at_rest = false;                  // the band ends at the goal: decelerate to rest
  double clearance = 0.25;                   // (m) beyond each obstacle's radius
  std::vector<LocalObstacle> obstacles;
  std::vector<std::pair<int, int>> pairs;    // (pose index >= 1, obstacle index) kept apart
  std::vector<LocalWall> walls;
  std::vector<std::pair<int, int>> wall_pairs;  // (pose index >= 1, wall index) kept apart
  std::vector<Vec2> reference;               // the polyline the poses follow (at least one point)
};

class TebNlp {
 public:
  TebNlp(TebNlpSetup setup, const TebBand& initial);

  int variables() const { return 5 * poses_ - 1; }
  int constraints() const { return int(rows_.size()); }
  int jacobianNonZeros() const { return nonZeros_; }
  int poses() const { return poses_; }

  std::vector<double> initialPoint() const { return x0_; }
  // Variable bounds (fixed poses: equal) and constraint bounds; +-2e19 is Ipopt's infinity.
  void bounds(double* xl, double* xu, double* gl, double* gu) const;
  double objective(const double* x) const;
  void objectiveGradient(const double* x, double* grad) const;
  void constraintValues(const double* x, double* g) const;
  // Row and column of every Jacobian non-zero, in the order jacobianValues writes them.
  void jacobianStructure(int* rows, int* cols) const;
  void jacobianValues(const double* x, double* values) const;
  TebBand band(const double* x) const;

  // The exact Hessian of the Lagrangian sigma f + sum lambda_r g_r, lower triangle (row >= column),
  // no duplicates, in the order hessianValues writes it.
  int hessianNonZeros() const { return int(hessianRows_.size()); }
  void hessianStructure(int* rows, int* cols) const;
  void hessianValues(const double* x, double sigma, const double* lambda, double* values) const;

  // A constraint's kind, for reports of which one a band violates.
  enum class Kind { Kinematics, Forward, Separation, Velocity, AngularVelocity, Time, AccelerationStart, Acceleration,
                    AccelerationEnd, AngularAccelerationStart, AngularAcceleration,
                    AngularAccelerationEnd, Obstacle, Wall };
  Kind kind(int row) const { return rows_[std::size_t(row)].kind; }
  // A row's identity, to carry its multiplier into the next cycle's program: kind, segment (pose for
  // obstacle and wall rows), obstacle or wall index (-1 otherwise).
  struct RowKey {
    Kind kind;
    int k;
    int obstacle;
    bool operator<(const RowKey& o) const {
      return kind != o.kind ? kind < o.kind : k != o.k ? k < o.k : obstacle < o.obstacle;
    }
  };
  RowKey rowKey(int row) const {
    const Row& r = rows_[std::size_t(row)];
    return {r.kind, r.k, r.obstacle};
  }
  // The variable of a previous program (of `poses` poses) that variable v of this one corresponds to,
  // pose i of this band having been pose origin[i] of that one (-1: none), for carrying bound
  // multipliers across cycles. An interval k maps to the interval after origin[k].
  int previousVariable(int v, const std::vector<int>& origin, int poses) const;
  // How far the constraint values g lie outside their bounds, the worst row (-1 if none violated).
  double maxViolation(const double* g, int* worstRow = nullptr) const;

 private:
  struct Row {
    Kind kind;
    int k;         // segment (or pose, for obstacles and walls)
    int obstacle;  // obstacle (or wall) index, -1 otherwise
    int offset;    // first Jacobian slot
    int count;     // Jacobian slots
    int hessian;   // first of its entries in rowHessianSlots_
  };
  struct Term;  // a value with its sparse gradient
  void evalRow(const Row& r, const double* x, Term& t) const;
  int localVariables(const Row& r, int* vars) const;  // the variables a nonlinear row reads (0: linear)
  SecondOrder rowSecondOrder(const Row& r, const SecondOrder* local) const;
  // The objective's per-pose and per-segment terms are weighted by the time they stand for, over
  // dt_ref (1 on a band of even intervals dt_ref), so that they sum like integrals over the band's
  // time: per-pose sums reward bunching poses where a term is small (docs/teb.md).
  double crossTrack(int i, const double* x) const;      // nu_i . (p_i - q_i) (m)
  double crossTimeShare(int i, const double* x) const;  // (dt_i-1 + dt_i) / (2 dt_ref)
  // An acceleration row's time share: its two intervals halved, or the first or last interval
  // (one mapping, intervalShare() in teb_nlp.cpp); `dts` gets the intervals' variables (-1 when
  // unused) and `shares` the derivatives.
  double timeShare(const Row& r, const double* x, int* dts, double* shares) const;
  SecondOrder timeShare(const Row& r, const SecondOrder* local) const;  // the same on local variables
  void buildHessianStructure();
  int dtIndex(int k) const { return 3 * poses_ + k; }
  int timeIndex(int i) const { return 4 * poses_ - 1 + i; }

  TebNlpSetup s_;
  int poses_ = 0;
  std::vector<double> x0_;
  std::vector<Row> rows_;
  int nonZeros_ = 0;
  std::vector<Vec2> crossPoint_, crossNormal_;  // q_i, nu_i per pose
  // Hessian pattern, and where each element's local Hessian entries go.
  std::vector<int> hessianRows_, hessianCols_;
  std::vector<int> rowHessianSlots_;            // per row: its local pairs (a >= b) in order
  std::vector<std::array<int, 3>> poseSlots_;   // per pose: (x,x), (y,x), (y,y)
  std::vector<int> dtSlots_;                    // per interval: (dt, dt)
  std::vector<std::array<int, 4>> crossSlots_;  // per pose i: (dt_i-1, x_i), (dt_i-1, y_i), (dt_i, x_i), (dt_i, y_i)
};

}  // namespace lightnav::local
