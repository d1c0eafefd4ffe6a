#include "lightnav/ldl/sparse_ldl.h"

#include <cstddef>

namespace lightnav::ldl {

bool SparseLdl::analyse(int n, const std::vector<int>& rows, const std::vector<int>& cols) {
  haveOrder_ = false;
  if (rows.size() != cols.size()) return false;
  return buildPattern(n, static_cast<int>(rows.size()), rows.data(), cols.data(), 0, pattern_);
}

bool SparseLdl::factorize(const std::vector<double>& tripletValues) {
  assemble(pattern_, tripletValues.data(), values_);
  const std::size_t n = static_cast<std::size_t>(pattern_.n);
  perm_.resize(n);
  colStart_.resize(n + 1);
  d_.resize(n);
  const auto storage = [&] {
    return FactorStorage{colStart_.data(), rowIndex_.data(), l_.data(), d_.data(), static_cast<std::int64_t>(l_.size())};
  };
  OrderedFactorResult r = factorReusingOrder(pattern_, values_, perm_.data(), haveOrder_, threshold_, storage());
  if (r.factor.status == FactorStatus::TooSmall) {  // perm_ holds the order that needs the room
    rowIndex_.resize(static_cast<std::size_t>(r.factor.neededEntries));
    l_.resize(static_cast<std::size_t>(r.factor.neededEntries));
    r = factorReusingOrder(pattern_, values_, perm_.data(), true, threshold_, storage());
  }
  haveOrder_ = r.factor.status == FactorStatus::Ok;
  rank_ = r.rank;
  negative_ = r.factor.negativePivots;
  return haveOrder_;
}

void SparseLdl::solve(std::vector<double>& rhs) const {
  work_.resize(static_cast<size_t>(pattern_.n));
  solveInPlace(pattern_.n, perm_.data(), colStart_.data(), rowIndex_.data(), l_.data(), d_.data(),
               rhs.data(), work_.data());
}

}  // namespace lightnav::ldl
