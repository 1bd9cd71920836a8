#pragma once
// The snake's potential U = EDT of the rasterized map points (Eq. 2.7) and its force ∇U,
// in pixels, with storage reused across fits on a thread (private to mapfit).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "isense/core/grid.hpp"
#include "isense/core/point_set.hpp"

namespace isense::mapfit::detail {

/// Samples like core::DistanceSampler on the pixel grid (bilinear interpolation of
/// cell-centre central differences, one-sided at the borders, points clamped onto the
/// rectangle of cell centres) and returns the same numbers, but computes the four
/// cell gradients on demand instead of holding two more grids: a fit then touches one
/// 2 MB grid instead of three, and a grid search's fits on one thread reuse it.
class SnakePotential {
 public:
  /// Rasterizes `map` (world units) on `geometry` and transforms it. Throws
  /// std::invalid_argument for a point outside the grid.
  void build(const core::PointSet& map, const core::GridGeometry& geometry);
  /// (∂U/∂col, ∂U/∂row) at pixel coordinates (x = col, y = row), pixels per pixel.
  Eigen::Vector2d gradient(double x, double y) const;
  const std::vector<double>& values() const { return u_; }
  std::size_t rows() const { return rows_; }
  std::size_t cols() const { return cols_; }

  /// This thread's instance (its buffers persist between fits).
  static SnakePotential& for_this_thread();

 private:
  double grad_x(std::size_t r, std::size_t c) const;  // central difference along a row
  double grad_y(std::size_t r, std::size_t c) const;  // along a column
  std::size_t rows_ = 0, cols_ = 0;
  core::BinaryGrid raster_;
  std::vector<double> u_;
  std::vector<std::int32_t> scratch_;
};

}  // namespace isense::mapfit::detail
