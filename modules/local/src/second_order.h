#pragma once
// Forward-mode second-order differentiation over a few local variables: a value with its gradient and
// Hessian. The TEB's element functions (a segment's velocity, an acceleration, the kinematic
// residual) depend on at most kMaxLocal variables each; evaluating them on this type gives their exact
// Hessian blocks for Ipopt's Hessian of the Lagrangian. (Jacobians are hand-derived in teb_nlp.cpp;
// tests compare both against finite differences.)
#include <cmath>

namespace lightnav::local {

constexpr int kMaxLocal = 8;

struct SecondOrder {
  int n = 0;  // number of local variables
  double v = 0;
  // Only the first n entries are meaningful, and of h only the lower triangle (h[i][j], j <= i): only
  // they are written (zeroing all 72 entries for a 2-variable obstacle row was most of its cost, and
  // the upper triangle doubled every operation's work).
  double g[kMaxLocal];
  double h[kMaxLocal][kMaxLocal];

  static SecondOrder constant(int n, double value) {
    SecondOrder r = sized(n, value);
    for (int i = 0; i < n; ++i) {
      r.g[i] = 0;
      for (int j = 0; j <= i; ++j) r.h[i][j] = 0;
    }
    return r;
  }
  // Local variable i of n, at `value`.
  static SecondOrder variable(int n, int i, double value) {
    SecondOrder r = constant(n, value);
    r.g[i] = 1;
    return r;
  }
  // n variables and a value; the caller writes g and the lower triangle of h.
  static SecondOrder sized(int n, double value) {
    SecondOrder r;
    r.n = n;
    r.v = value;
    return r;
  }
};

// f(a) with f' and f'' at a.v: the chain rule h = f' a.h + f'' a.g a.g'.
inline SecondOrder chain(const SecondOrder& a, double f, double df, double ddf) {
  SecondOrder r = SecondOrder::sized(a.n, f);
  for (int i = 0; i < a.n; ++i) {
    r.g[i] = df * a.g[i];
    for (int j = 0; j <= i; ++j) r.h[i][j] = df * a.h[i][j] + ddf * a.g[i] * a.g[j];
  }
  return r;
}

// op applied to the value, the gradient and the Hessian entry by entry (a sum or a difference).
template <class Op>
SecondOrder entrywise(const SecondOrder& a, const SecondOrder& b, Op op) {
  SecondOrder r = SecondOrder::sized(a.n, op(a.v, b.v));
  for (int i = 0; i < a.n; ++i) {
    r.g[i] = op(a.g[i], b.g[i]);
    for (int j = 0; j <= i; ++j) r.h[i][j] = op(a.h[i][j], b.h[i][j]);
  }
  return r;
}

inline SecondOrder operator+(const SecondOrder& a, const SecondOrder& b) {
  return entrywise(a, b, [](double x, double y) { return x + y; });
}
inline SecondOrder operator-(const SecondOrder& a, const SecondOrder& b) {
  return entrywise(a, b, [](double x, double y) { return x - y; });
}

inline SecondOrder operator*(double s, const SecondOrder& a) {
  SecondOrder r = SecondOrder::sized(a.n, s * a.v);
  for (int i = 0; i < a.n; ++i) {
    r.g[i] = s * a.g[i];
    for (int j = 0; j <= i; ++j) r.h[i][j] = s * a.h[i][j];
  }
  return r;
}

inline SecondOrder operator-(const SecondOrder& a, double c) {
  SecondOrder r = a;
  r.v -= c;
  return r;
}

inline SecondOrder operator*(const SecondOrder& a, const SecondOrder& b) {
  SecondOrder r = SecondOrder::sized(a.n, a.v * b.v);
  for (int i = 0; i < a.n; ++i) {
    r.g[i] = a.v * b.g[i] + b.v * a.g[i];
    for (int j = 0; j <= i; ++j)
      r.h[i][j] = a.v * b.h[i][j] + b.v * a.h[i][j] + a.g[i] * b.g[j] + b.g[i] * a.g[j];
  }
  return r;
}

inline SecondOrder reciprocal(const SecondOrder& a) {
  const double inv = 1 / a.v;
  return chain(a, inv, -inv * inv, 2 * inv * inv * inv);
}
inline SecondOrder operator/(const SecondOrder& a, const SecondOrder& b) { return a * reciprocal(b); }

inline SecondOrder sqrt(const SecondOrder& a) {
  const double s = std::sqrt(a.v);
  return chain(a, s, 0.5 / s, -0.25 / (s * a.v));
}
inline SecondOrder sin(const SecondOrder& a) { return chain(a, std::sin(a.v), std::cos(a.v), -std::sin(a.v)); }
inline SecondOrder cos(const SecondOrder& a) { return chain(a, std::cos(a.v), -std::sin(a.v), -std::cos(a.v)); }

}  // namespace lightnav::local
