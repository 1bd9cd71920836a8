#pragma once
/// 2-D and 3-D point sets: N × D row-major Eigen matrices, one point a row (D = 2 or 3).
#include <Eigen/Core>

namespace isense::core {

using PointSet = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Throws std::invalid_argument unless the set has 2 or 3 columns and only finite values.
void validate_point_set(const PointSet& points, const char* what);

}  // namespace isense::core
