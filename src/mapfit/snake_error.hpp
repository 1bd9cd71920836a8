#pragma once
// E(S(n), M) of thesis Eq. (2.17) for every iterate of one snake fit (private to mapfit).
#include <Eigen/Core>

#include "core/grid_nn.hpp"
#include "isense/core/point_set.hpp"

namespace isense::mapfit::detail {

/// Equals core::error_criterion(S, M).error (the same exact bucket-grid nearest-neighbour
/// index), but indexes M once per fit instead of once per iteration.
class SnakeErrorCriterion {
 public:
  explicit SnakeErrorCriterion(const core::PointSet& map_px);
  double operator()(const Eigen::MatrixX2d& snake_px) const;

 private:
  core::PointSet map_;
  core::detail::GridNearest2D map_index_;
};

}  // namespace isense::mapfit::detail
