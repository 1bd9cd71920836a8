// Rasterization known answers, half-open cells, and out-of-range reporting.
#include "isense/core/raster.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace isense::core {
namespace {

const GridGeometry kGeo{.x0 = 10.0, .y0 = -2.0, .resolution = 0.5, .rows = 4, .cols = 6};

PointSet points_of(std::initializer_list<std::pair<double, double>> xy) {
  PointSet p(static_cast<Eigen::Index>(xy.size()), 2);
  Eigen::Index i = 0;
  for (const auto& [x, y] : xy) p.row(i++) << x, y;
  return p;
}

TEST(Rasterize, KnownAnswers) {
  // (10, −2) is the centre of (0,0); (11.1, −1.2) is nearest the centre of (2,2);
  // (12.5, −0.5) the centre of the last cell (3,5).
  const PointSet pts = points_of({{10.0, -2.0}, {11.1, -1.2}, {11.0, -1.0}, {12.5, -0.5}});
  const RasterizeResult r = rasterize(pts, kGeo);
  EXPECT_EQ(r.inside, 4u);
  EXPECT_EQ(r.outside, 0u);
  EXPECT_TRUE(r.outside_rows.empty());
  EXPECT_EQ(r.counts(0, 0), 1u);
  EXPECT_EQ(r.counts(2, 2), 2u);
  EXPECT_EQ(r.counts(3, 5), 1u);
  std::uint32_t total = 0;
  std::size_t occupied = 0;
  for (std::size_t i = 0; i < r.counts.size(); ++i) {
    total += r.counts.values[i];
    occupied += r.occupied.values[i];
    EXPECT_EQ(r.occupied.values[i], r.counts.values[i] > 0 ? 1 : 0);
  }
  EXPECT_EQ(total, 4u);
  EXPECT_EQ(occupied, 3u);
  EXPECT_EQ(r.occupied.geometry.x0, kGeo.x0);
  EXPECT_EQ(r.counts.geometry.rows, kGeo.rows);
}

TEST(Rasterize, CellsAreHalfOpen) {
  // x = 10.25 is the boundary between columns 0 and 1: it belongs to column 1.
  // x = 9.75 is the lower edge of column 0: inside. x = 12.75 is the upper edge of
  // column 5: outside.
  const PointSet pts = points_of({{10.25, -2.0}, {9.75, -2.0}, {12.75, -2.0}, {10.0, -2.25}});
  const RasterizeResult r = rasterize(pts, kGeo);
  EXPECT_EQ(r.counts(0, 1), 1u);
  EXPECT_EQ(r.counts(0, 0), 2u);  // (9.75, −2) and (10, −2.25): both lower edges
  EXPECT_EQ(r.outside, 1u);
  ASSERT_EQ(r.outside_rows.size(), 1u);
  EXPECT_EQ(r.outside_rows[0], 2u);
}

TEST(Rasterize, OutsidePointsAreCountedAndListed) {
  const PointSet pts =
      points_of({{0.0, 0.0}, {10.0, -2.0}, {100.0, -2.0}, {11.0, 5.0}, {11.0, -1.0}});
  const RasterizeResult r = rasterize(pts, kGeo);
  EXPECT_EQ(r.inside, 2u);
  EXPECT_EQ(r.outside, 3u);
  EXPECT_EQ(r.outside_rows, (std::vector<std::size_t>{0, 2, 3}));
  RasterizeOptions strict;
  strict.outside = RasterizeOptions::Outside::kThrow;
  EXPECT_THROW(rasterize(pts, kGeo, strict), std::invalid_argument);
  EXPECT_NO_THROW(rasterize(points_of({{10.0, -2.0}}), kGeo, strict));
}

TEST(Rasterize, RoundTripThroughFeaturePoints) {
  const PointSet pts = points_of({{10.0, -2.0}, {11.5, -0.5}, {12.0, -1.5}});
  const PointSet centres = feature_points(rasterize(pts, kGeo).occupied);
  ASSERT_EQ(centres.rows(), 3);
  // Row-major order: (0,0), (1,4), (3,3).
  EXPECT_EQ(centres(0, 0), 10.0);
  EXPECT_EQ(centres(0, 1), -2.0);
  EXPECT_EQ(centres(1, 0), 12.0);
  EXPECT_EQ(centres(1, 1), -1.5);
  EXPECT_EQ(centres(2, 0), 11.5);
  EXPECT_EQ(centres(2, 1), -0.5);
}

TEST(Rasterize, EmptySetGivesEmptyGrid) {
  const RasterizeResult r = rasterize(PointSet(0, 2), kGeo);
  EXPECT_EQ(r.inside, 0u);
  EXPECT_EQ(r.outside, 0u);
  EXPECT_EQ(r.occupied.size(), kGeo.cell_count());
}

TEST(Rasterize, RejectsBadInput) {
  EXPECT_THROW(rasterize(PointSet::Zero(2, 3), kGeo), std::invalid_argument);
  PointSet nan = points_of({{std::numeric_limits<double>::quiet_NaN(), 0.0}});
  EXPECT_THROW(rasterize(nan, kGeo), std::invalid_argument);
  GridGeometry bad = kGeo;
  bad.resolution = 0.0;
  EXPECT_THROW(rasterize(points_of({{0.0, 0.0}}), bad), std::invalid_argument);
}

}  // namespace
}  // namespace isense::core
