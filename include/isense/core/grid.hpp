#pragma once
/// Regular 2-D grids placed in the map's world frame (the 525×525 maps of thesis §2.3).
///
/// Frame convention, declared once: cell (row, col) has its centre at
///   x = x0 + col · resolution,   y = y0 + row · resolution,
/// so columns run along +x and rows along +y (row 0 is the lowest y; an image viewer that
/// puts row 0 at the top shows the map flipped vertically). A cell covers the half-open
/// square [x − res/2, x + res/2) × [y − res/2, y + res/2) around its centre.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "isense/core/point_set.hpp"

namespace isense::core {

/// Integer index of one cell.
struct CellIndex {
  std::size_t row = 0;
  std::size_t col = 0;
  bool operator==(const CellIndex&) const = default;
};

/// Where a grid lies in the world and how many cells it has.
struct GridGeometry {
  double x0 = 0.0;          ///< world x of the centre of cell (0,0), map units
  double y0 = 0.0;          ///< world y of the centre of cell (0,0), map units
  double resolution = 1.0;  ///< cell size, map units per cell (> 0)
  std::size_t rows = 0;     ///< cells along y (≥ 1)
  std::size_t cols = 0;     ///< cells along x (≥ 1)

  /// Throws OptionError naming the field: finite origin, finite resolution > 0,
  /// rows, cols ≥ 1 and each < 2^30 (so squared pixel distances fit comfortably).
  void Validate() const;

  /// A unit-resolution grid at the origin, the pixel frame of an image.
  static GridGeometry pixels(std::size_t rows, std::size_t cols);

  std::size_t cell_count() const { return rows * cols; }
  std::size_t index(std::size_t row, std::size_t col) const { return row * cols + col; }

  /// Continuous cell coordinates: col_of_x(x0) = 0, one unit per cell.
  double col_of_x(double x) const { return (x - x0) / resolution; }
  double row_of_y(double y) const { return (y - y0) / resolution; }
  /// World coordinates of continuous cell coordinates (inverse of the above).
  double x_of_col(double col) const { return x0 + col * resolution; }
  double y_of_row(double row) const { return y0 + row * resolution; }

  /// World (x, y) of a cell centre.
  Eigen::Vector2d cell_centre(std::size_t row, std::size_t col) const;
  /// The cell whose square contains (x, y); nullopt outside the grid or for NaN.
  std::optional<CellIndex> cell_at(double x, double y) const;
};

/// The smallest grid of the given resolution whose cell squares cover every point of a
/// 2-D set, plus `margin` map units on each side. Throws std::invalid_argument for an
/// empty or non-2-D set, a non-positive resolution or a negative margin.
GridGeometry grid_covering(const PointSet& points, double resolution, double margin = 0.0);

/// Row-major cell values with their geometry; values.size() == geometry.cell_count().
template <typename T>
struct Grid {
  GridGeometry geometry;
  std::vector<T> values;

  Grid() = default;
  explicit Grid(const GridGeometry& g, T fill = T{}) : geometry(g), values(g.cell_count(), fill) {}
  /// A pixel-frame grid (origin 0, resolution 1).
  Grid(std::size_t rows, std::size_t cols, T fill = T{})
      : Grid(GridGeometry::pixels(rows, cols), fill) {}

  std::size_t rows() const { return geometry.rows; }
  std::size_t cols() const { return geometry.cols; }
  std::size_t size() const { return values.size(); }
  T& operator()(std::size_t row, std::size_t col) { return values[geometry.index(row, col)]; }
  const T& operator()(std::size_t row, std::size_t col) const {
    return values[geometry.index(row, col)];
  }
  T* row_data(std::size_t row) { return values.data() + row * geometry.cols; }
  const T* row_data(std::size_t row) const { return values.data() + row * geometry.cols; }
};

/// Non-zero cells are features (occupied map cells); zero cells are free.
using BinaryGrid = Grid<std::uint8_t>;

/// Throws std::invalid_argument (prefixed by `what`) unless the geometry is valid and
/// holds exactly value_count cells.
void validate_grid_shape(const GridGeometry& geometry, std::size_t value_count, const char* what);
template <typename T>
void validate_grid(const Grid<T>& grid, const char* what) {
  validate_grid_shape(grid.geometry, grid.values.size(), what);
}

/// World coordinates of the centres of the non-zero cells, in row-major order.
PointSet feature_points(const BinaryGrid& grid);

}  // namespace isense::core
