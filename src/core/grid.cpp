#include "isense/core/grid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "isense/core/error.hpp"

namespace isense::core {
namespace {
constexpr std::size_t kMaxSide = std::size_t{1} << 30;
}  // namespace

void GridGeometry::Validate() const {
  if (!std::isfinite(x0)) throw OptionError("x0", "must be finite");
  if (!std::isfinite(y0)) throw OptionError("y0", "must be finite");
  if (!std::isfinite(resolution) || resolution <= 0.0)
    throw OptionError("resolution", "must be finite and > 0");
  if (rows < 1 || rows >= kMaxSide) throw OptionError("rows", "must be in [1, 2^30)");
  if (cols < 1 || cols >= kMaxSide) throw OptionError("cols", "must be in [1, 2^30)");
}

GridGeometry GridGeometry::pixels(std::size_t rows, std::size_t cols) {
  GridGeometry g;
  g.rows = rows;
  g.cols = cols;
  return g;
}

Eigen::Vector2d GridGeometry::cell_centre(std::size_t row, std::size_t col) const {
  return {x_of_col(static_cast<double>(col)), y_of_row(static_cast<double>(row))};
}

std::optional<CellIndex> GridGeometry::cell_at(double x, double y) const {
  // floor(v + ½) puts each boundary in the upper cell: the squares are half-open.
  const double c = std::floor(col_of_x(x) + 0.5);
  const double r = std::floor(row_of_y(y) + 0.5);
  // Written so that NaN fails every comparison and lands outside.
  if (!(c >= 0.0 && c < static_cast<double>(cols) && r >= 0.0 && r < static_cast<double>(rows)))
    return std::nullopt;
  return CellIndex{static_cast<std::size_t>(r), static_cast<std::size_t>(c)};
}

GridGeometry grid_covering(const PointSet& points, double resolution, double margin) {
  validate_point_set(points, "grid_covering");
  if (points.cols() != 2) throw std::invalid_argument("grid_covering: points must be 2-D");
  if (!std::isfinite(resolution) || resolution <= 0.0)
    throw std::invalid_argument("grid_covering: resolution must be finite and > 0");
  if (!std::isfinite(margin) || margin < 0.0)
    throw std::invalid_argument("grid_covering: margin must be finite and >= 0");
  const Eigen::Vector2d lo = points.colwise().minCoeff().transpose().array() - margin;
  const Eigen::Vector2d hi = points.colwise().maxCoeff().transpose().array() + margin;
  GridGeometry g;
  g.x0 = lo.x();
  g.y0 = lo.y();
  g.resolution = resolution;
  // The last cell must contain hi: its index is floor((hi − lo)/res + ½).
  g.cols = static_cast<std::size_t>(std::floor((hi.x() - lo.x()) / resolution + 0.5)) + 1;
  g.rows = static_cast<std::size_t>(std::floor((hi.y() - lo.y()) / resolution + 0.5)) + 1;
  try {
    g.Validate();
  } catch (const OptionError& e) {
    throw std::invalid_argument(std::string("grid_covering: grid too large: ") + e.what());
  }
  return g;
}

void validate_grid_shape(const GridGeometry& geometry, std::size_t value_count, const char* what) {
  try {
    geometry.Validate();
  } catch (const OptionError& e) {
    throw std::invalid_argument(std::string(what) + ": geometry." + e.what());
  }
  if (value_count != geometry.cell_count())
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(value_count) +
                                " values for a " + std::to_string(geometry.rows) + "x" +
                                std::to_string(geometry.cols) + " grid");
}

PointSet feature_points(const BinaryGrid& grid) {
  validate_grid(grid, "feature_points");
  std::size_t n = 0;
  for (const std::uint8_t v : grid.values) n += v != 0;
  PointSet points(static_cast<Eigen::Index>(n), 2);
  Eigen::Index k = 0;
  for (std::size_t r = 0; r < grid.rows(); ++r)
    for (std::size_t c = 0; c < grid.cols(); ++c)
      if (grid(r, c) != 0) points.row(k++) = grid.geometry.cell_centre(r, c).transpose();
  return points;
}

}  // namespace isense::core
