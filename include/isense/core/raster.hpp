#pragma once
/// Rasterizing a 2-D point set (an arc map's points, a reference map) onto a grid, the
/// binary image whose distance map is the snake's potential (thesis §2.2.2).
#include <cstdint>
#include <vector>

#include "isense/core/grid.hpp"

namespace isense::core {

struct RasterizeOptions {
  /// What to do with a point outside every cell of the grid.
  enum class Outside {
    kSkip,   ///< leave it out of the grid; counted in RasterizeResult::outside
    kThrow,  ///< throw std::invalid_argument naming the first such point
  };
  Outside outside = Outside::kSkip;
  void Validate() const {}
};

struct RasterizeResult {
  BinaryGrid occupied;                ///< 1 where at least one point fell, else 0
  Grid<std::uint32_t> counts;         ///< points per cell (saturates at 2^32 − 1)
  std::size_t inside = 0;             ///< points that fell in a cell
  std::size_t outside = 0;            ///< points outside the grid, not rasterized
  std::vector<std::size_t> outside_rows;  ///< their row indices in the input, ascending
};

/// Puts every point of a 2-D set in the cell whose square contains it (half-open cells,
/// see grid.hpp). Points outside the grid are never dropped silently: they are counted
/// and listed (kSkip) or rejected (kThrow). An empty set gives an empty grid. Throws
/// std::invalid_argument for a 3-D or non-finite set or an invalid geometry.
RasterizeResult rasterize(const PointSet& points, const GridGeometry& geometry,
                          const RasterizeOptions& options = {});

}  // namespace isense::core
