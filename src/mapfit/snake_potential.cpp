#include "mapfit/snake_potential.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "core/bilinear.hpp"
#include "isense/core/distance_transform.hpp"

namespace isense::mapfit::detail {

void SnakePotential::build(const core::PointSet& map, const core::GridGeometry& geometry) {
  geometry.Validate();
  rows_ = geometry.rows;
  cols_ = geometry.cols;
  raster_.geometry = geometry;
  raster_.values.assign(geometry.cell_count(), 0);
  for (Eigen::Index i = 0; i < map.rows(); ++i) {
    const auto cell = geometry.cell_at(map(i, 0), map(i, 1));
    if (!cell)
      throw std::invalid_argument("snake potential: map point " + std::to_string(i) + " is outside the grid");
    raster_.values[cell->row * cols_ + cell->col] = 1;
  }
  core::distance_map_into(raster_, u_, scratch_);
}

// core::DistanceSampler's central_differences with resolution 1, term for term.
double SnakePotential::grad_x(std::size_t r, std::size_t c) const {
  const double* v = u_.data() + r * cols_;
  if (cols_ == 1) return 0.0;
  if (c == 0) return (v[1] - v[0]) / 1.0;
  if (c == cols_ - 1) return (v[c] - v[c - 1]) / 1.0;
  return (v[c + 1] - v[c - 1]) / 2.0;
}

double SnakePotential::grad_y(std::size_t r, std::size_t c) const {
  const double* v = u_.data() + c;
  if (rows_ == 1) return 0.0;
  if (r == 0) return (v[cols_] - v[0]) / 1.0;
  if (r == rows_ - 1) return (v[r * cols_] - v[(r - 1) * cols_]) / 1.0;
  return (v[(r + 1) * cols_] - v[(r - 1) * cols_]) / 2.0;
}

using core::detail::locate;  // the cell lookup DistanceSampler uses

Eigen::Vector2d SnakePotential::gradient(double x, double y) const {
  std::size_t c0 = 0, r0 = 0;
  double fx = 0.0, fy = 0.0;
  locate(x, cols_, c0, fx);
  locate(y, rows_, r0, fy);
  const double w00 = (1 - fx) * (1 - fy), w01 = fx * (1 - fy), w10 = (1 - fx) * fy, w11 = fx * fy;
  if (c0 >= 1 && c0 + 2 < cols_ && r0 >= 1 && r0 + 2 < rows_) {
    // Interior: the 4×4 neighbourhood holds every central difference needed.
    const double* a = u_.data() + r0 * cols_ + c0;  // cell (r0, c0)
    const std::size_t w = cols_;
    const double gx00 = (a[1] - a[-1]) / 2.0, gx01 = (a[2] - a[0]) / 2.0;
    const double gx10 = (a[w + 1] - a[w - 1]) / 2.0, gx11 = (a[w + 2] - a[w]) / 2.0;
    const double gy00 = (a[w] - a[-static_cast<std::ptrdiff_t>(w)]) / 2.0;
    const double gy01 = (a[w + 1] - a[1 - static_cast<std::ptrdiff_t>(w)]) / 2.0;
    const double gy10 = (a[2 * w] - a[0]) / 2.0, gy11 = (a[2 * w + 1] - a[1]) / 2.0;
    return {w00 * gx00 + w01 * gx01 + w10 * gx10 + w11 * gx11, w00 * gy00 + w01 * gy01 + w10 * gy10 + w11 * gy11};
  }
  const std::size_t c1 = cols_ > 1 ? c0 + 1 : c0, r1 = rows_ > 1 ? r0 + 1 : r0;
  const double gx = w00 * grad_x(r0, c0) + w01 * grad_x(r0, c1) + w10 * grad_x(r1, c0) + w11 * grad_x(r1, c1);
  const double gy = w00 * grad_y(r0, c0) + w01 * grad_y(r0, c1) + w10 * grad_y(r1, c0) + w11 * grad_y(r1, c1);
  return {gx, gy};
}

SnakePotential& SnakePotential::for_this_thread() {
  thread_local SnakePotential potential;
  return potential;
}

}  // namespace isense::mapfit::detail
