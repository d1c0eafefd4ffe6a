#include "lightnav/ldl/sparse_ldl.h"

#include <algorithm>
#include <cstddef>

namespace lightnav::ldl {

bool SparseLdl::analyse(int n, const std::vector<int>& rows, const std::vector<int>& cols) {
  haveOrder_ = false;
  if (rows.size() != cols.size()) return false;
  return buildPattern(n, static_cast<int>(rows.size()), rows.data(), cols.data(), 0, pattern_);
}

bool SparseLdl::factorize(const std::vector<double>& tripletValues) {
  assemble(pattern_, tripletValues.data(), values_);
  const int n = pattern_.n;
  colStart_.resize(static_cast<size_t>(n) + 1);
  d_.resize(static_cast<size_t>(n));
  auto attempt = [&] {
    FactorStorage storage{colStart_.data(), rowIndex_.data(), l_.data(), d_.data(),
                          static_cast<std::int64_t>(l_.size())};
    FactorResult r = factorInOrder(pattern_, values_, order_.perm.data(), threshold_ * kGrowthAllowance, storage);
    if (r.status == FactorStatus::TooSmall) {
      rowIndex_.resize(static_cast<size_t>(r.neededEntries));
      l_.resize(static_cast<size_t>(r.neededEntries));
      storage = {colStart_.data(), rowIndex_.data(), l_.data(), d_.data(), r.neededEntries};
      r = factorInOrder(pattern_, values_, order_.perm.data(), threshold_ * kGrowthAllowance, storage);
    }
    negative_ = r.negativePivots;
    return r.status == FactorStatus::Ok;
  };
  if (haveOrder_ && attempt()) {
    rank_ = n;
    return true;
  }
  order_ = choosePivotOrder(pattern_, &values_, threshold_, threshold_);
  rank_ = order_.rank;
  haveOrder_ = order_.rank == n && attempt();
  return haveOrder_;
}

void SparseLdl::solve(std::vector<double>& rhs) const {
  work_.resize(static_cast<size_t>(pattern_.n));
  solveInPlace(pattern_.n, order_.perm.data(), colStart_.data(), rowIndex_.data(), l_.data(), d_.data(),
               rhs.data(), work_.data());
}

}  // namespace lightnav::ldl
