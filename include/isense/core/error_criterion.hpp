#pragma once
/// The symmetric point-set error criterion of thesis Eq. (2.2)/(2.6).
#include "isense/core/point_set.hpp"

namespace isense::core {

struct ErrorCriterionOptions {
  /// Treat B as a closed polyline (its rows in order, last joined to first) and measure
  /// distances to the nearest point on its segments, the line-integral form of Eq. (2.20).
  bool polyline_b = false;
  unsigned threads = 1;  ///< workers for the queries (1 = the benchmark's one core)
};

struct ErrorCriterionResult {
  double error = 0.0;   ///< E(A,B) = ½ (a_to_b + b_to_a)
  double a_to_b = 0.0;  ///< mean over a∈A of min over b∈B of d(a,b)
  double b_to_a = 0.0;  ///< mean over b∈B of min over a∈A of d(a,b)
};

/// E(A,B) of Eq. (2.2) in 2-D or 3-D. Both sets non-empty, same dimension, finite;
/// otherwise std::invalid_argument. With polyline_b, B needs ≥ 2 points and the b_to_a
/// term is the length-weighted mean over the polyline of the distance to A (Eq. 2.20),
/// integrated exactly per segment by adaptive subdivision.
ErrorCriterionResult error_criterion(const PointSet& a, const PointSet& b,
                                     const ErrorCriterionOptions& options = {});

}  // namespace isense::core
