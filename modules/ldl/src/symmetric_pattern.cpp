#include <algorithm>
#include <limits>

#include "lightnav/ldl/sparse_ldl.h"

namespace lightnav::ldl {
namespace {
constexpr int kNoSlot = std::numeric_limits<int>::min();
}

bool buildPattern(int n, int nz, const int* rows, const int* cols, int base, SymmetricPattern& out) {
  if (n < 0 || nz < 0) return false;
  out.n = n;
  std::vector<int> count(static_cast<size_t>(n) + 1, 0);
  for (int k = 0; k < nz; ++k) {
    const int i = rows[k] - base, j = cols[k] - base;
    if (i < 0 || i >= n || j < 0 || j >= n) return false;
    if (i != j) ++count[i + 1], ++count[j + 1];
  }
  // Both triangles of every off-diagonal triplet, then each column sorted and made unique.
  std::vector<int> start(count);
  for (int c = 0; c < n; ++c) start[c + 1] += start[c];
  std::vector<int> all(static_cast<size_t>(start[n]));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int k = 0; k < nz; ++k) {
    const int i = rows[k] - base, j = cols[k] - base;
    if (i == j) continue;
    all[fill[j]++] = i;
    all[fill[i]++] = j;
  }
  out.colStart.assign(static_cast<size_t>(n) + 1, 0);
  out.rowIndex.clear();
  out.rowIndex.reserve(all.size());
  for (int c = 0; c < n; ++c) {
    auto b = all.begin() + start[c], e = all.begin() + start[c + 1];
    std::sort(b, e);
    e = std::unique(b, e);
    out.rowIndex.insert(out.rowIndex.end(), b, e);
    out.colStart[c + 1] = static_cast<int>(out.rowIndex.size());
  }
  auto position = [&](int row, int col) {
    auto b = out.rowIndex.begin() + out.colStart[col], e = out.rowIndex.begin() + out.colStart[col + 1];
    return static_cast<int>(std::lower_bound(b, e, row) - out.rowIndex.begin());
  };
  out.tripletTarget.assign(2 * static_cast<size_t>(nz), kNoSlot);
  for (int k = 0; k < nz; ++k) {
    const int i = rows[k] - base, j = cols[k] - base;
    if (i == j) {
      out.tripletTarget[2 * k] = -1 - i;
    } else {
      out.tripletTarget[2 * k] = position(i, j);
      out.tripletTarget[2 * k + 1] = position(j, i);
    }
  }
  return true;
}

void assemble(const SymmetricPattern& pattern, const double* tripletValues, SymmetricValues& out) {
  out.offDiagonal.assign(pattern.rowIndex.size(), 0.0);
  out.diagonal.assign(static_cast<size_t>(pattern.n), 0.0);
  const size_t nz = pattern.tripletTarget.size() / 2;
  for (size_t k = 0; k < nz; ++k) {
    const int a = pattern.tripletTarget[2 * k], b = pattern.tripletTarget[2 * k + 1];
    if (a < 0) {
      out.diagonal[static_cast<size_t>(-1 - a)] += tripletValues[k];
    } else {
      out.offDiagonal[static_cast<size_t>(a)] += tripletValues[k];
      out.offDiagonal[static_cast<size_t>(b)] += tripletValues[k];
    }
  }
}

}  // namespace lightnav::ldl
