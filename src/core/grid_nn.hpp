#pragma once
// Exact 2-D nearest-neighbour queries on a uniform bucket grid (private to core).
// About 2 points a cell; a query scans square rings of cells around its own until the
// distance from the query to the scanned block's open sides exceeds the best distance
// (often after its own cell alone, for points on curves). Far queries (beyond kMaxRings) fall back
// to the k-d tree, so outliers cannot make a query cost O(N).
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "isense/core/kdtree.hpp"
#include "isense/core/point_set.hpp"

namespace isense::core::detail {

class GridNearest2D {
 public:
  explicit GridNearest2D(const PointSet& points);
  /// Squared distance to the nearest point.
  double nearest_sq(double x, double y) const;

 private:
  static constexpr long kMaxRings = 6;
  double x0_ = 0, y0_ = 0, inv_cell_ = 1, cell_ = 1;
  long nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_;  // cell c holds xy_[start_[c] .. start_[c+1])
  std::vector<double> xy_;            // points sorted by cell, interleaved x, y
  const PointSet* points_;
  mutable std::unique_ptr<KdTree> fallback_;
  mutable std::once_flag fallback_once_;
};

}  // namespace isense::core::detail
