#include "grid_nn.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isense::core::detail {

GridNearest2D::GridNearest2D(const PointSet& points) : points_(&points) {
  validate_point_set(points, "GridNearest2D");
  const Eigen::Index n = points.rows();
  const double xmin = points.col(0).minCoeff(), xmax = points.col(0).maxCoeff();
  const double ymin = points.col(1).minCoeff(), ymax = points.col(1).maxCoeff();
  const double w = xmax - xmin, h = ymax - ymin;
  // Cell side for ~2 points a cell over the bounding box; a degenerate (line) box uses
  // its length so the cell count stays O(N).
  const double area = std::max(w * h, std::max(w, h) * std::max(w, h) / static_cast<double>(n));
  cell_ = std::sqrt(2.0 * area / static_cast<double>(n));
  if (!(cell_ > 0)) cell_ = 1.0;  // all points coincide
  inv_cell_ = 1.0 / cell_;
  x0_ = xmin;
  y0_ = ymin;
  nx_ = std::max<long>(1, static_cast<long>(w * inv_cell_) + 1);
  ny_ = std::max<long>(1, static_cast<long>(h * inv_cell_) + 1);
  std::vector<std::uint32_t> cell_of(static_cast<std::size_t>(n));
  start_.assign(static_cast<std::size_t>(nx_ * ny_ + 1), 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const long cx = std::min(nx_ - 1, static_cast<long>((points(i, 0) - x0_) * inv_cell_));
    const long cy = std::min(ny_ - 1, static_cast<long>((points(i, 1) - y0_) * inv_cell_));
    cell_of[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(cy * nx_ + cx);
    ++start_[cell_of[static_cast<std::size_t>(i)] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  xy_.resize(static_cast<std::size_t>(2 * n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::uint32_t at = fill[cell_of[static_cast<std::size_t>(i)]]++;
    xy_[2 * at] = points(i, 0);
    xy_[2 * at + 1] = points(i, 1);
  }
}

double GridNearest2D::nearest_sq(double x, double y) const {
  const long cx = std::clamp(static_cast<long>(std::floor((x - x0_) * inv_cell_)), 0L, nx_ - 1);
  const long cy = std::clamp(static_cast<long>(std::floor((y - y0_) * inv_cell_)), 0L, ny_ - 1);
  double best = std::numeric_limits<double>::infinity();
  auto scan = [&](long gx, long gy) {
    if (gx < 0 || gy < 0 || gx >= nx_ || gy >= ny_) return;
    const std::size_t c = static_cast<std::size_t>(gy * nx_ + gx);
    for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
      const double dx = xy_[2 * k] - x, dy = xy_[2 * k + 1] - y;
      best = std::min(best, dx * dx + dy * dy);
    }
  };
  const long max_ring = std::max(nx_, ny_);
  // After rings 0..r, an unscanned point lies in a cell beyond one of the block's sides
  // that stop short of the grid's edge; its distance is at least q's distance to that side.
  // The margin absorbs the rounding between cell assignment and the side's coordinate.
  const double margin = 1e-9 * cell_;
  auto lower_bound = [&](long r) {
    double b = std::numeric_limits<double>::infinity();
    if (cx - r > 0) b = std::min(b, x - (x0_ + static_cast<double>(cx - r) * cell_));
    if (cx + r < nx_ - 1) b = std::min(b, x0_ + static_cast<double>(cx + r + 1) * cell_ - x);
    if (cy - r > 0) b = std::min(b, y - (y0_ + static_cast<double>(cy - r) * cell_));
    if (cy + r < ny_ - 1) b = std::min(b, y0_ + static_cast<double>(cy + r + 1) * cell_ - y);
    return b - margin;
  };
  for (long r = 0; r <= max_ring; ++r) {
    if (r > kMaxRings) break;
    if (r == 0) {
      scan(cx, cy);
    } else {
      for (long gx = cx - r; gx <= cx + r; ++gx) {
        scan(gx, cy - r);
        scan(gx, cy + r);
      }
      for (long gy = cy - r + 1; gy <= cy + r - 1; ++gy) {
        scan(cx - r, gy);
        scan(cx + r, gy);
      }
    }
    const double bound = lower_bound(r);
    if (bound == std::numeric_limits<double>::infinity() || (bound > 0 && bound * bound >= best)) return best;
  }
  std::call_once(fallback_once_, [&] { fallback_ = std::make_unique<KdTree>(*points_); });
  const double q[2] = {x, y};
  return fallback_->nearest(q).second;
}

}  // namespace isense::core::detail
