#include "isense/core/raster.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace isense::core {

RasterizeResult rasterize(const PointSet& points, const GridGeometry& geometry,
                          const RasterizeOptions& options) {
  options.Validate();
  validate_grid_shape(geometry, geometry.cell_count(), "rasterize");
  if (points.rows() > 0) validate_point_set(points, "rasterize");
  if (points.cols() != 2)
    throw std::invalid_argument("rasterize: points must be 2-D, got " +
                                std::to_string(points.cols()) + " columns");
  RasterizeResult result;
  result.occupied = BinaryGrid(geometry);
  result.counts = Grid<std::uint32_t>(geometry);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const auto cell = geometry.cell_at(points(i, 0), points(i, 1));
    if (!cell) {
      if (options.outside == RasterizeOptions::Outside::kThrow)
        throw std::invalid_argument("rasterize: point " + std::to_string(i) + " (" +
                                    std::to_string(points(i, 0)) + ", " +
                                    std::to_string(points(i, 1)) + ") is outside the grid");
      ++result.outside;
      result.outside_rows.push_back(static_cast<std::size_t>(i));
      continue;
    }
    ++result.inside;
    result.occupied(cell->row, cell->col) = 1;
    std::uint32_t& n = result.counts(cell->row, cell->col);
    if (n < std::numeric_limits<std::uint32_t>::max()) ++n;
  }
  return result;
}

}  // namespace isense::core
