// Grid geometry: validation, world↔cell conversions, covering grids.
#include "isense/core/grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "isense/core/error.hpp"

namespace isense::core {
namespace {

// Conversions are a multiply and an add each way.
constexpr double kRoundTripTol = 1e-12;

const GridGeometry kGeo{.x0 = -1.25, .y0 = 3.0, .resolution = 0.05, .rows = 525, .cols = 400};

std::string option_error_field(const GridGeometry& g) {
  try {
    g.Validate();
  } catch (const OptionError& e) {
    return std::string(e.what()).substr(0, std::string(e.what()).find(':'));
  }
  return "";
}

TEST(GridGeometry, ValidateNamesTheField) {
  EXPECT_EQ(option_error_field(kGeo), "");
  GridGeometry g = kGeo;
  g.resolution = -1.0;
  EXPECT_EQ(option_error_field(g), "resolution");
  g = kGeo;
  g.resolution = std::numeric_limits<double>::infinity();
  EXPECT_EQ(option_error_field(g), "resolution");
  g = kGeo;
  g.x0 = std::nan("");
  EXPECT_EQ(option_error_field(g), "x0");
  g = kGeo;
  g.y0 = std::numeric_limits<double>::infinity();
  EXPECT_EQ(option_error_field(g), "y0");
  g = kGeo;
  g.rows = 0;
  EXPECT_EQ(option_error_field(g), "rows");
  g = kGeo;
  g.cols = std::size_t{1} << 30;
  EXPECT_EQ(option_error_field(g), "cols");
}

TEST(GridGeometry, CellCentresFollowTheFrameConvention) {
  const Eigen::Vector2d c00 = kGeo.cell_centre(0, 0);
  EXPECT_EQ(c00.x(), kGeo.x0);
  EXPECT_EQ(c00.y(), kGeo.y0);
  const Eigen::Vector2d c = kGeo.cell_centre(2, 7);  // row along y, column along x
  EXPECT_NEAR(c.x(), -1.25 + 7 * 0.05, kRoundTripTol);
  EXPECT_NEAR(c.y(), 3.0 + 2 * 0.05, kRoundTripTol);
  EXPECT_EQ(kGeo.index(2, 7), 2u * 400u + 7u);
  EXPECT_EQ(kGeo.cell_count(), 525u * 400u);
}

TEST(GridGeometry, WorldCellRoundTrip) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  for (int i = 0; i < 100; ++i) {
    const double x = u(rng), y = u(rng);
    EXPECT_NEAR(kGeo.x_of_col(kGeo.col_of_x(x)), x, kRoundTripTol);
    EXPECT_NEAR(kGeo.y_of_row(kGeo.row_of_y(y)), y, kRoundTripTol);
  }
  for (std::size_t r = 0; r < kGeo.rows; r += 37)
    for (std::size_t c = 0; c < kGeo.cols; c += 41) {
      const Eigen::Vector2d p = kGeo.cell_centre(r, c);
      const auto cell = kGeo.cell_at(p.x(), p.y());
      ASSERT_TRUE(cell.has_value());
      EXPECT_EQ(*cell, (CellIndex{r, c}));
    }
}

TEST(GridGeometry, CellAtOutsideAndNaN) {
  const GridGeometry g = GridGeometry::pixels(3, 4);
  EXPECT_EQ(g.cell_at(-0.5, 0.0), (CellIndex{0, 0}));  // lower edge belongs to the cell
  EXPECT_FALSE(g.cell_at(-0.5001, 0.0).has_value());
  EXPECT_FALSE(g.cell_at(3.5, 0.0).has_value());        // upper edge does not
  EXPECT_EQ(g.cell_at(3.4999, 2.4999), (CellIndex{2, 3}));
  EXPECT_FALSE(g.cell_at(0.0, 2.5).has_value());
  EXPECT_FALSE(g.cell_at(std::nan(""), 0.0).has_value());
  EXPECT_FALSE(g.cell_at(0.0, -std::numeric_limits<double>::infinity()).has_value());
  EXPECT_FALSE(g.cell_at(1e300, 1e300).has_value());
}

TEST(GridGeometry, CoveringGridContainsEveryPoint) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-2.0, 3.0);
  PointSet pts(200, 2);
  for (Eigen::Index i = 0; i < pts.rows(); ++i) pts.row(i) << u(rng), 0.5 * u(rng);
  for (const double margin : {0.0, 0.3}) {
    const GridGeometry g = grid_covering(pts, 0.07, margin);
    EXPECT_NO_THROW(g.Validate());
    for (Eigen::Index i = 0; i < pts.rows(); ++i) {
      EXPECT_TRUE(g.cell_at(pts(i, 0), pts(i, 1)).has_value()) << i;
      for (const double dx : {-margin, margin})
        EXPECT_TRUE(g.cell_at(pts(i, 0) + dx, pts(i, 1) - dx).has_value());
    }
  }
  EXPECT_THROW(grid_covering(PointSet(0, 2), 1.0), std::invalid_argument);
  EXPECT_THROW(grid_covering(PointSet::Zero(3, 3), 1.0), std::invalid_argument);
  EXPECT_THROW(grid_covering(pts, 0.0), std::invalid_argument);
  EXPECT_THROW(grid_covering(pts, 1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(grid_covering(pts, 1e-12), std::invalid_argument);  // too many cells
}

TEST(Grid, ConstructionAccessAndValidation) {
  Grid<int> grid(kGeo, 7);
  EXPECT_EQ(grid.rows(), 525u);
  EXPECT_EQ(grid.cols(), 400u);
  EXPECT_EQ(grid.size(), grid.geometry.cell_count());
  grid(3, 2) = -1;
  EXPECT_EQ(grid.values[3 * 400 + 2], -1);
  EXPECT_EQ(grid.row_data(3)[2], -1);
  EXPECT_NO_THROW(validate_grid(grid, "test"));
  grid.values.push_back(0);
  EXPECT_THROW(validate_grid(grid, "test"), std::invalid_argument);
  const Grid<double> pixels(2, 3, 1.5);
  EXPECT_EQ(pixels.geometry.resolution, 1.0);
  EXPECT_EQ(pixels.geometry.x0, 0.0);
  EXPECT_EQ(pixels(1, 2), 1.5);
}

TEST(Grid, FeaturePointsAreCellCentresOfNonZeroCells) {
  BinaryGrid grid(GridGeometry{.x0 = 1.0, .y0 = 2.0, .resolution = 0.5, .rows = 2, .cols = 3});
  grid(0, 2) = 1;
  grid(1, 0) = 9;
  const PointSet p = feature_points(grid);
  ASSERT_EQ(p.rows(), 2);
  EXPECT_EQ(p(0, 0), 2.0);
  EXPECT_EQ(p(0, 1), 2.0);
  EXPECT_EQ(p(1, 0), 1.0);
  EXPECT_EQ(p(1, 1), 2.5);
  EXPECT_EQ(feature_points(BinaryGrid(2, 2)).rows(), 0);
}

}  // namespace
}  // namespace isense::core
