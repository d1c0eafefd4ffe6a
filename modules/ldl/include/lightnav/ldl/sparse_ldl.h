#pragma once
// Sparse symmetric indefinite LDL' factorization with 1x1 pivots, for the KKT systems of Ipopt.
//
// Why: Ipopt's only linear solver in Debian is MUMPS, whose fixed cost per factorization (about 2 ms
// here) dominates the TEB cycle, whose KKT systems have a few hundred to a few
// thousand rows and a banded structure. This factorization costs microseconds on those.
//
// How: the pivot order is chosen on the numbers (minimum degree among the pivots that pass a
// relative threshold, as MA27's 1x1 pivots do), so the zero diagonal of a constraint row is not
// used before the row has been filled; later factorizations of the same pattern reuse that order
// (an up-looking LDL' over the elimination tree) and choose anew only when a pivot fails.
//
// The functions work on caller-owned arrays so that the factor can live in the work arrays of the
// MA27 calling convention (src/ma27_interface.cpp); SparseLdl wraps them for C++ callers.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lightnav::ldl {

/// The symmetric pattern of an n x n matrix given as triplets, both triangles stored, without the
/// diagonal, column-compressed; and where each triplet's value is added.
struct SymmetricPattern {
  int n = 0;                       ///< rows and columns
  std::vector<int> colStart;       ///< n + 1 offsets into rowIndex
  std::vector<int> rowIndex;       ///< off-diagonal rows of each column, both triangles
  std::vector<int> tripletTarget;  ///< per triplet 2 slots: off-diagonal positions, or (-1 - row) for a diagonal
};

/// Builds the pattern from nz triplets (rows[k], cols[k]) with indices from `base` (0 or 1).
/// Entries may lie in either triangle; repeated entries are summed. Returns false when an index is
/// out of range.
bool buildPattern(int n, int nz, const int* rows, const int* cols, int base, SymmetricPattern& out);

/// Values of the pattern: the off-diagonal entries in rowIndex order and the diagonal.
struct SymmetricValues {
  std::vector<double> offDiagonal;
  std::vector<double> diagonal;
};
void assemble(const SymmetricPattern& pattern, const double* tripletValues, SymmetricValues& out);

/// A pivot order: perm[k] is the row eliminated k-th.
struct PivotOrder {
  std::vector<int> perm;
  int rank = 0;               ///< pivots found; < n when the matrix is (numerically) singular
  std::int64_t factorEntries = 0;  ///< off-diagonal entries of L in this order
};

/// Chooses the order by eliminating on the numbers: the next pivot is the row of least degree whose
/// diagonal passes |d| >= preferred * max |off-diagonal of its column|; when no row passes, the row
/// with the largest such ratio if it passes `least` (MA27's u); else the order ends there (rank < n).
/// With `values` null, the order is minimum degree on the pattern alone (for sizing).
PivotOrder choosePivotOrder(const SymmetricPattern& pattern, const SymmetricValues* values, double preferred,
                            double least);

/// Factoring in an order chosen with threshold u accepts entries of L up to 1 / (u kGrowthAllowance):
/// the order then survives the next factorizations of a solve, whose numbers drift (an active
/// inequality's pivot near -s/z). bench_teb (50 poses, 20 obstacles, Ipopt's u = 1e-8): with an
/// allowance of 1 a new order was chosen in 60 % of the factorizations (107 ms per cycle), with
/// 1e-4 in 1 % (51 ms). Ordering with a stricter threshold (1e-3, 1e-2) instead made the factor
/// 4-7x larger and the cycle slower.
constexpr double kGrowthAllowance = 1e-4;

/// Column-compressed L (unit diagonal not stored) and D of P A P' = L D L', in caller storage.
struct FactorStorage {
  int* colStart = nullptr;  ///< n + 1
  int* rowIndex = nullptr;  ///< capacity entries
  double* l = nullptr;      ///< capacity entries
  double* d = nullptr;      ///< n
  std::int64_t capacity = 0;
};

enum class FactorStatus {
  Ok,
  TooSmall,      ///< capacity < the entries needed (neededEntries says how many)
  PivotFailed,   ///< a pivot was zero or an entry of L grew past 1 / threshold in this order
};
struct FactorResult {
  FactorStatus status = FactorStatus::Ok;
  std::int64_t neededEntries = 0;
  int negativePivots = 0;  ///< the inertia's negative count when Ok (Sylvester)
};

/// Factors in the given order (an up-looking LDL' over the elimination tree); fails when an entry
/// of L exceeds 1 / threshold or a pivot is zero.
FactorResult factorInOrder(const SymmetricPattern& pattern, const SymmetricValues& values, const int* perm,
                           double threshold, const FactorStorage& out);

/// The factorization policy of a solve's many factorizations of one pattern: in the stored order
/// `perm` when `reuse` holds and its pivots pass (threshold * kGrowthAllowance, as above), else in a
/// new order chosen with `threshold` (choosePivotOrder), written to `perm` (n ints).
struct OrderedFactorResult {
  FactorResult factor;  ///< Ok, TooSmall (grow the storage and call again with reuse), or PivotFailed
  int rank = 0;         ///< n when factored or TooSmall; below n when the matrix is singular
};
OrderedFactorResult factorReusingOrder(const SymmetricPattern& pattern, const SymmetricValues& values, int* perm,
                                       bool reuse, double threshold, const FactorStorage& out);

/// Solves A x = b in place with a factor from factorInOrder; `work` holds n doubles.
void solveInPlace(int n, const int* perm, const int* colStart, const int* rowIndex, const double* l,
                  const double* d, double* rhs, double* work);

/// The same for C++ callers, owning its storage.
class SparseLdl {
 public:
  /// threshold: the relative pivot threshold (MA27's u), in (0, 1).
  explicit SparseLdl(double threshold = 1e-8) : threshold_(threshold) {}
  /// Triplets with 0-based indices, either triangle, duplicates summed. False on a bad index.
  bool analyse(int n, const std::vector<int>& rows, const std::vector<int>& cols);
  /// Factors the matrix with these triplet values; false when it is singular.
  bool factorize(const std::vector<double>& tripletValues);
  int negativeEigenvalues() const { return negative_; }
  int rank() const { return rank_; }
  /// Solves A x = b in place (after a successful factorize).
  void solve(std::vector<double>& rhs) const;

 private:
  double threshold_;
  SymmetricPattern pattern_;
  SymmetricValues values_;
  bool haveOrder_ = false;
  std::vector<int> perm_, colStart_, rowIndex_;
  std::vector<double> l_, d_;
  mutable std::vector<double> work_;
  int negative_ = 0, rank_ = 0;
};

}  // namespace lightnav::ldl
