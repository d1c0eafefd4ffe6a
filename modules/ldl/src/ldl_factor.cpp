// Factoring in a given order: the up-looking LDL' (row k of L by a sparse triangular solve over the
// elimination tree), as in T. Davis' LDL, written for the symmetric pattern of symmetric_pattern.cpp
// and caller-owned storage; the policy that reuses an order across a solve's factorizations; the
// solve with the factor.
#include <algorithm>
#include <cmath>

#include "lightnav/ldl/sparse_ldl.h"

namespace lightnav::ldl {

FactorResult factorInOrder(const SymmetricPattern& pattern, const SymmetricValues& values, const int* perm,
                           double threshold, const FactorStorage& out) {
  const int n = pattern.n;
  FactorResult result;
  std::vector<int> inverse(n), parent(n), flag(n), count(n), stack(n);
  for (int k = 0; k < n; ++k) inverse[perm[k]] = k;

  // Elimination tree and column counts of L.
  for (int k = 0; k < n; ++k) {
    parent[k] = -1;
    flag[k] = k;
    count[k] = 0;
    const int a = perm[k];
    for (int p = pattern.colStart[a]; p < pattern.colStart[a + 1]; ++p) {
      for (int i = inverse[pattern.rowIndex[p]]; i < k && flag[i] != k; i = parent[i]) {
        if (parent[i] == -1) parent[i] = k;
        ++count[i];
        flag[i] = k;
      }
    }
  }
  out.colStart[0] = 0;
  for (int k = 0; k < n; ++k) out.colStart[k + 1] = out.colStart[k] + count[k];
  result.neededEntries = out.colStart[n];
  if (result.neededEntries > out.capacity) {
    result.status = FactorStatus::TooSmall;
    return result;
  }

  // Row k of L and d_k from the rows above it.
  const double largestEntry = 1.0 / threshold;
  std::vector<double> y(n, 0.0);
  for (int k = 0; k < n; ++k) {
    int top = n;
    flag[k] = k;
    count[k] = 0;
    const int a = perm[k];
    y[k] = values.diagonal[a];
    for (int p = pattern.colStart[a]; p < pattern.colStart[a + 1]; ++p) {
      int i = inverse[pattern.rowIndex[p]];
      if (i > k) continue;
      y[i] += values.offDiagonal[p];
      int length = 0;
      for (; flag[i] != k; i = parent[i]) {
        stack[length++] = i;
        flag[i] = k;
      }
      while (length > 0) stack[--top] = stack[--length];
    }
    double dk = y[k];
    y[k] = 0.0;
    for (; top < n; ++top) {
      const int i = stack[top];
      const double yi = y[i];
      y[i] = 0.0;
      const int end = out.colStart[i] + count[i];
      for (int p = out.colStart[i]; p < end; ++p) y[out.rowIndex[p]] -= out.l[p] * yi;
      const double lki = yi / out.d[i];
      if (!(std::abs(lki) <= largestEntry)) {
        result.status = FactorStatus::PivotFailed;
        return result;
      }
      dk -= lki * yi;
      out.rowIndex[end] = k;
      out.l[end] = lki;
      ++count[i];
    }
    if (!(std::abs(dk) > 0.0) || !std::isfinite(dk)) {
      result.status = FactorStatus::PivotFailed;
      return result;
    }
    out.d[k] = dk;
    if (dk < 0.0) ++result.negativePivots;
  }
  return result;
}

OrderedFactorResult factorReusingOrder(const SymmetricPattern& pattern, const SymmetricValues& values, int* perm,
                                       bool reuse, double threshold, const FactorStorage& out) {
  const int n = pattern.n;
  const double refactorThreshold = threshold * kGrowthAllowance;
  OrderedFactorResult r;
  r.rank = n;
  if (reuse) {
    r.factor = factorInOrder(pattern, values, perm, refactorThreshold, out);
    if (r.factor.status != FactorStatus::PivotFailed) return r;
  }
  const PivotOrder order = choosePivotOrder(pattern, &values, threshold, threshold);
  if (order.rank < n) {
    r.factor.status = FactorStatus::PivotFailed;
    r.rank = order.rank;
    return r;
  }
  std::copy(order.perm.begin(), order.perm.end(), perm);
  r.factor = factorInOrder(pattern, values, perm, refactorThreshold, out);
  if (r.factor.status == FactorStatus::PivotFailed) r.rank = n - 1;  // the new order's pivots failed in this pass
  return r;
}

void solveInPlace(int n, const int* perm, const int* colStart, const int* rowIndex, const double* l,
                  const double* d, double* rhs, double* work) {
  for (int k = 0; k < n; ++k) work[k] = rhs[perm[k]];
  for (int j = 0; j < n; ++j) {
    const double yj = work[j];
    for (int p = colStart[j]; p < colStart[j + 1]; ++p) work[rowIndex[p]] -= l[p] * yj;
  }
  for (int j = 0; j < n; ++j) work[j] /= d[j];
  for (int j = n - 1; j >= 0; --j) {
    double s = work[j];
    for (int p = colStart[j]; p < colStart[j + 1]; ++p) s -= l[p] * work[rowIndex[p]];
    work[j] = s;
  }
  for (int k = 0; k < n; ++k) rhs[perm[k]] = work[k];
}

}  // namespace lightnav::ldl
