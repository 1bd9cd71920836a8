#include "isense/core/point_set.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace isense::core {

void validate_point_set(const PointSet& points, const char* what) {
  if (points.cols() != 2 && points.cols() != 3)
    throw std::invalid_argument(std::string(what) + ": points must have 2 or 3 coordinates, got " +
                                std::to_string(points.cols()));
  if (points.rows() == 0) throw std::invalid_argument(std::string(what) + ": empty point set");
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    for (Eigen::Index j = 0; j < points.cols(); ++j)
      if (!std::isfinite(points(i, j)))
        throw std::invalid_argument(std::string(what) + ": point " + std::to_string(i) +
                                    " has a non-finite coordinate");
}

}  // namespace isense::core
