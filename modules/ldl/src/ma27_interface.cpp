// The MA27 calling convention (Fortran: every argument by pointer, 1-based triplets) over
// lightnav::ldl, for Ipopt's run-time HSL loader. Ipopt owns every array; the factor lives in them:
//   IW: [header 8][perm n][L column starts n + 1][L row indices]
//   A:  [the matrix's nz triplet values, written by Ipopt][D n][L entries]
// The header records the pattern (n, nz) for MA27CD. Whether a factorization reuses the pivot order
// of the one before is decided from this thread's own record (PatternCache), never from IW: Ipopt
// allocates IW afresh for every solve, and its uninitialised memory can still hold an earlier
// solve's header, whose order (chosen on other values) would then be reused or not depending on
// the heap's history: measured, bench_teb's iteration count changed with unrelated code in the
// bench (32.5 / 33.0 per cycle).
// Status codes as MA27 reports them and Ipopt reads them: INFO(1) = 0 ok, 3 singular (INFO(2) the
// rank), -3 / -4 IW / A too small (INFO(2) the size needed), 1 an index out of range; INFO(15) the
// number of negative eigenvalues. MA27CD reports nothing (Ipopt 3.11 gives it no INFO array).
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "lightnav/ldl/ipopt_linear_solver.h"
#include "lightnav/ldl/sparse_ldl.h"

namespace {

using lightnav::ldl::FactorResult;
using lightnav::ldl::FactorStatus;
using lightnav::ldl::FactorStorage;

constexpr int kHeader = 8;
enum HeaderField { kN, kNz };  // slots 2 to 7 unused

std::int64_t integersNeeded(int n, std::int64_t entries) { return kHeader + 2 * std::int64_t(n) + 1 + entries; }
std::int64_t doublesNeeded(int n, int nz, std::int64_t entries) { return std::int64_t(nz) + n + entries; }

int clampToInt(std::int64_t v) { return static_cast<int>(std::min<std::int64_t>(v, 2147483647)); }

// The last pattern MA27BD built, with its triplets: Ipopt factorizes the same KKT pattern several
// times per iteration (inertia corrections) and every iteration of a solve, so comparing the
// triplets (memcmp) replaces rebuilding the pattern at every factorization (docs/ldl.md). With it,
// the pivot order of the analysis's last successful factorization: MA27AD starts an analysis (a new
// solve), whose first factorization chooses its order on its own values. Per thread, as Ipopt
// calls from the solving thread.
struct PatternCache {
  int n = -1, nz = -1;
  std::vector<int> irn, icn;
  lightnav::ldl::SymmetricPattern pattern;
  bool valid = false;
  std::vector<int> order;  // n entries when haveOrder
  bool haveOrder = false;

  // The pattern of these triplets (built, forgetting the order, unless they are the cached ones);
  // null if an index is out of range.
  const lightnav::ldl::SymmetricPattern* get(int N, int NZ, const int* rows, const int* cols) {
    const std::size_t bytes = std::size_t(std::max(NZ, 0)) * sizeof(int);
    const bool same = valid && N == n && NZ == nz && (bytes == 0 || (std::memcmp(rows, irn.data(), bytes) == 0 &&
                                                                     std::memcmp(cols, icn.data(), bytes) == 0));
    if (!same) {
      valid = haveOrder = false;
      if (!lightnav::ldl::buildPattern(N, NZ, rows, cols, 1, pattern)) return nullptr;
      n = N, nz = NZ;
      irn.assign(rows, rows + std::max(NZ, 0));
      icn.assign(cols, cols + std::max(NZ, 0));
      valid = true;
    }
    return &pattern;
  }
};
thread_local PatternCache patternCache;

}  // namespace

namespace lightnav::ldl {
const char* ipoptLinearSolverName() { return "ma27"; }
}  // namespace lightnav::ldl

extern "C" {

void ma27id_(int* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
  cntl[0] = 0.1;  // the relative pivot threshold u (Ipopt sets its own, ma27_pivtol)
}

void ma27ad_(const int* n, const int* nz, const int* irn, const int* icn, int* /*iw*/, const int* /*liw*/,
             int* ikeep, int* /*iw1*/, int* nsteps, int* iflag, const int* /*icntl*/, const double* /*cntl*/,
             int* info, double* ops) {
  std::fill(info, info + 20, 0);
  *ops = 0.0;
  *nsteps = 1;
  patternCache.haveOrder = false;
  const lightnav::ldl::SymmetricPattern* pattern = patternCache.get(*n, *nz, irn, icn);
  if (!pattern) {
    info[0] = *iflag = 1;
    return;
  }
  std::fill(ikeep, ikeep + 3 * std::int64_t(*n), 0);
  // Sizes from a minimum-degree order on the pattern; the numeric order may need more (then -3/-4).
  const std::int64_t entries = lightnav::ldl::choosePivotOrder(*pattern, nullptr, 0.0, 0.0).factorEntries;
  info[4] = clampToInt(doublesNeeded(*n, *nz, entries));
  info[5] = clampToInt(integersNeeded(*n, entries));
  *iflag = 0;
}

void ma27bd_(const int* n, const int* nz, const int* irn, const int* icn, double* a, const int* la, int* iw,
             const int* liw, const int* /*ikeep*/, const int* /*nsteps*/, int* maxfrt, int* /*iw1*/,
             const int* /*icntl*/, const double* cntl, int* info) {
  std::fill(info, info + 20, 0);
  const int N = *n, NZ = *nz;
  *maxfrt = std::max(N, 1);  // MA27CD's W: the solve's work vector
  const lightnav::ldl::SymmetricPattern* cached = patternCache.get(N, NZ, irn, icn);
  if (!cached) {
    info[0] = 1;
    return;
  }
  const lightnav::ldl::SymmetricPattern& pattern = *cached;
  // Room for the header, the order and L's column starts in IW, for D in A, before any write.
  if (std::int64_t(*liw) < integersNeeded(N, 0)) {
    info[0] = -3;
    info[1] = clampToInt(integersNeeded(N, 0));
    return;
  }
  if (std::int64_t(*la) < doublesNeeded(N, NZ, 0)) {
    info[0] = -4;
    info[1] = clampToInt(doublesNeeded(N, NZ, 0));
    return;
  }
  lightnav::ldl::SymmetricValues values;
  lightnav::ldl::assemble(pattern, a, values);
  const double threshold = std::clamp(cntl[0], 1e-12, 0.5);
  const bool sameOrder = patternCache.haveOrder;
  int* perm = iw + kHeader;
  if (sameOrder) std::copy(patternCache.order.begin(), patternCache.order.end(), perm);
  FactorStorage storage;
  storage.colStart = perm + N;
  storage.rowIndex = storage.colStart + N + 1;
  storage.d = a + NZ;
  storage.l = storage.d + N;
  storage.capacity = std::max<std::int64_t>(
      0, std::min<std::int64_t>(std::int64_t(*liw) - integersNeeded(N, 0), std::int64_t(*la) - doublesNeeded(N, NZ, 0)));

  // Ipopt's threshold u (ma27_pivtol, 1e-8 by default) for a new order: an active inequality's row
  // has a pivot near -s/z, tiny and harmless (it condenses into H + J' (z/s) J).
  const lightnav::ldl::OrderedFactorResult ordered =
      lightnav::ldl::factorReusingOrder(pattern, values, perm, sameOrder, threshold, storage);
  const FactorResult& result = ordered.factor;
  if (ordered.rank < N) {
    info[0] = 3;
    info[1] = ordered.rank;
    return;
  }
  if (result.status == FactorStatus::TooSmall) {
    if (std::int64_t(*liw) < integersNeeded(N, result.neededEntries)) {
      info[0] = -3;
      info[1] = clampToInt(integersNeeded(N, result.neededEntries));
    } else {
      info[0] = -4;
      info[1] = clampToInt(doublesNeeded(N, NZ, result.neededEntries));
    }
    return;
  }
  iw[kN] = N;
  iw[kNz] = NZ;
  patternCache.order.assign(perm, perm + N);
  patternCache.haveOrder = true;
  info[8] = clampToInt(doublesNeeded(N, NZ, result.neededEntries));
  info[9] = clampToInt(integersNeeded(N, result.neededEntries));
  info[14] = result.negativePivots;
}

void ma27cd_(const int* n, const double* a, const int* /*la*/, const int* iw, const int* /*liw*/, double* w,
             const int* /*maxfrt*/, double* rhs, int* /*iw1*/, const int* /*nsteps*/, const int* /*icntl*/,
             const void* /*cntl: Ipopt 3.11 passes CNTL here, 3.12+ INFO; neither is touched*/) {
  const int N = *n;
  const int* perm = iw + kHeader;
  const int* colStart = perm + N;
  const int* rowIndex = colStart + N + 1;
  const double* d = a + iw[kNz];
  const double* l = d + N;
  lightnav::ldl::solveInPlace(N, perm, colStart, rowIndex, l, d, rhs, w);
}

}  // extern "C"
