#pragma once
// The least squares the step-length law studies share: y = basis(item) . c
// over the items, the minimum-norm solution (one short straight walk does
// not determine every term of a law).

#include <cstddef>
#include <vector>

#include <Eigen/Dense>

namespace stepfis::bench {

template <class Item, class Basis, class Target>
Eigen::VectorXd minimumNormFit(const std::vector<const Item*>& items, const Basis& basis, const Target& target) {
  const auto k = static_cast<Eigen::Index>(basis(*items.front()).size());
  Eigen::MatrixXd a(static_cast<Eigen::Index>(items.size()), k);
  Eigen::VectorXd b(static_cast<Eigen::Index>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto row = basis(*items[i]);
    for (Eigen::Index j = 0; j < k; ++j) a(static_cast<Eigen::Index>(i), j) = row[static_cast<std::size_t>(j)];
    b(static_cast<Eigen::Index>(i)) = target(*items[i]);
  }
  return a.completeOrthogonalDecomposition().solve(b);
}

}  // namespace stepfis::bench
