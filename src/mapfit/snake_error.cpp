#include "mapfit/snake_error.hpp"

#include <cmath>

namespace isense::mapfit::detail {

SnakeErrorCriterion::SnakeErrorCriterion(const core::PointSet& map_px) : map_(map_px), map_index_(map_) {}

double SnakeErrorCriterion::operator()(const Eigen::MatrixX2d& snake_px) const {
  const core::PointSet s = snake_px;
  const core::detail::GridNearest2D snake_index(s);
  double s_to_m = 0.0, m_to_s = 0.0;
  for (Eigen::Index i = 0; i < s.rows(); ++i) s_to_m += std::sqrt(map_index_.nearest_sq(s(i, 0), s(i, 1)));
  for (Eigen::Index i = 0; i < map_.rows(); ++i) m_to_s += std::sqrt(snake_index.nearest_sq(map_(i, 0), map_(i, 1)));
  return 0.5 * (s_to_m / static_cast<double>(s.rows()) + m_to_s / static_cast<double>(map_.rows()));
}

}  // namespace isense::mapfit::detail
