// Choosing the pivot order on the numbers: a right-looking elimination with minimum degree among
// the pivots that pass the preferred threshold. A row that does not pass now (a constraint row's
// zero diagonal) waits until an elimination updates it, so the order is found in O(updates) (rows
// kept in one list per degree); when only waiting rows are left, the one of least degree that
// passes the least threshold is taken.
#include <algorithm>
#include <cmath>
#include <vector>

#include "lightnav/ldl/sparse_ldl.h"

namespace lightnav::ldl {
namespace {

struct Entry {
  int col;
  double value;
};

class Elimination {
 public:
  Elimination(const SymmetricPattern& pattern, const SymmetricValues* values, double preferred, double least)
      : n_(pattern.n), numeric_(values != nullptr), preferred_(preferred), least_(least), rows_(pattern.n),
        diagonal_(pattern.n, 1.0), position_(pattern.n, -1), state_(pattern.n, kQueued), first_(pattern.n + 1, -1),
        next_(pattern.n, -1), previous_(pattern.n, -1), listedAt_(pattern.n, -1) {
    for (int c = 0; c < n_; ++c) {
      rows_[c].reserve(static_cast<size_t>(pattern.colStart[c + 1] - pattern.colStart[c]));
      for (int p = pattern.colStart[c]; p < pattern.colStart[c + 1]; ++p)
        rows_[c].push_back({pattern.rowIndex[p], numeric_ ? values->offDiagonal[p] : 0.0});
      if (numeric_) diagonal_[c] = values->diagonal[c];
    }
    for (int c = n_ - 1; c >= 0; --c) list(c);  // so that ties start with the lowest row
  }

  PivotOrder run() {
    PivotOrder order;
    order.perm.reserve(n_);
    for (;;) {
      int p = popQueued();
      if (p >= 0) {
        if (ratio(p) < preferred_) {
          state_[p] = kWaiting;  // until an elimination changes its row
          continue;
        }
      } else {
        p = bestWaiting();  // every row left is below the preferred threshold
        if (p < 0) break;
      }
      order.factorEntries += static_cast<std::int64_t>(rows_[p].size());
      order.perm.push_back(p);
      eliminate(p);
    }
    order.rank = static_cast<int>(order.perm.size());
    return order;
  }

 private:
  enum State : char { kQueued, kWaiting, kDone };

  int degree(int r) const { return static_cast<int>(rows_[r].size()); }

  // The queue: a list of rows per degree (the classic minimum-degree buckets), so that taking the
  // least degree and moving an updated row are O(1); among equal degrees the last listed goes first.
  void list(int r) {
    const int d = degree(r);
    previous_[r] = -1;
    next_[r] = first_[d];
    if (first_[d] >= 0) previous_[first_[d]] = r;
    first_[d] = r;
    listedAt_[r] = d;
    leastDegree_ = std::min(leastDegree_, d);
  }

  void unlist(int r) {
    const int d = listedAt_[r];
    if (d < 0) return;
    if (previous_[r] >= 0) next_[previous_[r]] = next_[r]; else first_[d] = next_[r];
    if (next_[r] >= 0) previous_[next_[r]] = previous_[r];
    listedAt_[r] = -1;
  }

  // The queued row of least degree, or -1.
  int popQueued() {
    for (; leastDegree_ <= n_; ++leastDegree_)
      if (first_[leastDegree_] >= 0) {
        const int r = first_[leastDegree_];
        unlist(r);
        return r;
      }
    return -1;
  }

  // (Re)queues r at its current degree.
  void enqueue(int r) {
    unlist(r);
    state_[r] = kQueued;
    list(r);
  }

  // |d| / max |off-diagonal| of row p (infinite for a lone row, 0 for a zero or invalid pivot).
  double ratio(int p) const {
    const double d = std::abs(diagonal_[p]);
    if (!(d > 0.0) || !std::isfinite(d)) return 0.0;
    if (!numeric_) return HUGE_VAL;
    double largest = 0.0;
    for (const Entry& e : rows_[p]) largest = std::max(largest, std::abs(e.value));
    return largest > 0.0 ? d / largest : HUGE_VAL;
  }

  // The waiting row of least degree that passes the least threshold (ties: the larger ratio), or -1.
  int bestWaiting() const {
    int best = -1;
    double bestRatio = 0.0;
    for (int r = 0; r < n_; ++r) {
      if (state_[r] != kWaiting) continue;
      const double q = ratio(r);
      if (q < least_ || q <= 0.0) continue;
      if (best < 0 || degree(r) < degree(best) || (degree(r) == degree(best) && q > bestRatio)) best = r, bestRatio = q;
    }
    return best;
  }

  // Schur complement update of every neighbour's row with pivot p, which leaves them.
  void eliminate(int p) {
    state_[p] = kDone;
    const double dp = diagonal_[p];
    const std::vector<Entry>& column = rows_[p];
    for (const Entry& ei : column) {
      const int i = ei.col;
      std::vector<Entry>& row = rows_[i];
      for (size_t k = 0; k < row.size(); ++k) position_[row[k].col] = static_cast<int>(k);
      const double li = ei.value / dp;
      for (const Entry& ej : column) {
        const double update = li * ej.value;
        if (ej.col == i) {
          diagonal_[i] -= update;
        } else if (position_[ej.col] >= 0) {
          row[position_[ej.col]].value -= update;
        } else {
          position_[ej.col] = static_cast<int>(row.size());
          row.push_back({ej.col, -update});
        }
      }
      const int at = position_[p];
      for (const Entry& e : row) position_[e.col] = -1;
      row[at] = row.back();
      row.pop_back();
      enqueue(i);
    }
    rows_[p].clear();
    rows_[p].shrink_to_fit();
  }

  int n_;
  bool numeric_;
  double preferred_, least_;
  std::vector<std::vector<Entry>> rows_;
  std::vector<double> diagonal_;
  std::vector<int> position_;
  std::vector<State> state_;
  std::vector<int> first_;     // per degree: the first row listed, or -1
  std::vector<int> next_, previous_;  // per row: its neighbours in its degree's list, or -1
  std::vector<int> listedAt_;  // per row: the degree it is listed at, -1 when not listed
  int leastDegree_ = 0;        // no list below it holds a row
};

}  // namespace

PivotOrder choosePivotOrder(const SymmetricPattern& pattern, const SymmetricValues* values, double preferred,
                            double least) {
  return Elimination(pattern, values, preferred, std::min(least, preferred)).run();
}

}  // namespace lightnav::ldl
