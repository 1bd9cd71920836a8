#include "isense/report/raster_image.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "figure_files.hpp"

namespace isense::report {
namespace {

using core::PointSet;
using testing::expect_figure;
using testing::expect_invalid;
using testing::ScratchDir;

/// Distance to a circle of radius 2 on a rows × cols grid of 5 cm cells.
RasterImage distance_image(int rows, int cols) {
  RasterImage image;
  image.title = "Distance transform";
  image.x_label = "x [m]";
  image.y_label = "y [m]";
  image.color_bar_label = "distance [m]";
  image.resolution = 0.05;
  image.origin_x = -0.5 * cols * image.resolution;
  image.origin_y = -0.5 * rows * image.resolution;
  image.values.resize(rows, cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x = image.origin_x + (c + 0.5) * image.resolution;
      const double y = image.origin_y + (r + 0.5) * image.resolution;
      image.values(r, c) = std::abs(std::hypot(x, y) - 2.0);
    }
  }
  PointSet ring(60, 2);
  for (int i = 0; i < 60; ++i) {
    ring(i, 0) = 2.0 * std::cos(2.0 * M_PI * i / 60);
    ring(i, 1) = 2.0 * std::sin(2.0 * M_PI * i / 60);
  }
  image.point_sets = {testing::points_layer("points", ring)};
  image.point_sets[0].color = Color{255, 0, 0};
  image.curves = {testing::curve_layer("circle", ring, true)};
  return image;
}

class RasterImageFormat : public ::testing::TestWithParam<std::string> {};

TEST_P(RasterImageFormat, WritesImageWithOverlaysAndColorBar) {
  ScratchDir dir;
  const auto path = dir / ("dt." + GetParam());
  write_raster_image(path, distance_image(80, 120));
  expect_figure(path, 800, 600, "Distance transform");
}

TEST_P(RasterImageFormat, WritesConstantImageWithGivenValueRangeAndNoColorBar) {
  ScratchDir dir;
  RasterImage image;
  image.values = Eigen::MatrixXd::Constant(3, 4, 7.0);
  image.value_range = AxisRange{0.0, 5.0};  // every cell clamped to the top colour
  image.color_bar = false;
  image.color_map = ColorMap::kInferno;
  const auto path = dir / ("flat." + GetParam());
  write_raster_image(path, image);
  expect_figure(path, 800, 600, "");
}

INSTANTIATE_TEST_SUITE_P(Formats, RasterImageFormat, ::testing::ValuesIn(testing::formats()));

TEST(RasterImage, SvgEmbedsTheCellsAsOneBitmap) {
  // 90 000 cells as rectangles would be tens of megabytes.
  ScratchDir dir;
  const auto path = dir / "big.svg";
  write_raster_image(path, distance_image(300, 300));
  const std::string svg = testing::read_bytes(path);
  EXPECT_EQ(testing::count_of(svg, "<image"), 1u);
  EXPECT_LT(svg.size(), 3u * 1024u * 1024u);
}

TEST(RasterImage, RejectsInvalidInput) {
  ScratchDir dir;
  auto with = [](auto change) {
    RasterImage image = distance_image(4, 5);
    change(image);
    return image;
  };
  const std::vector<std::pair<RasterImage, std::string>> cases{
      {with([](RasterImage& i) { i.values.resize(0, 5); }), "RasterImage.values"},
      {with([](RasterImage& i) { i.values(2, 3) = std::numeric_limits<double>::quiet_NaN(); }),
       "RasterImage.values(2, 3)"},
      {with([](RasterImage& i) { i.resolution = 0.0; }), "RasterImage.resolution"},
      {with([](RasterImage& i) { i.origin_x = std::numeric_limits<double>::infinity(); }),
       "RasterImage.origin_x"},
      {with([](RasterImage& i) { i.value_range = AxisRange{1.0, 0.0}; }),
       "RasterImage.value_range"},
      {with([](RasterImage& i) { i.point_sets[0].points = PointSet::Zero(2, 4); }),
       "RasterImage.point_sets[0].points"},
      {with([](RasterImage& i) { i.curves[0].line_width = std::nan(""); }),
       "RasterImage.curves[0].line_width"},
      {with([](RasterImage& i) { i.color_bar_label = "\t"; }), "RasterImage.color_bar_label"},
  };
  for (const auto& [image, field] : cases) {
    SCOPED_TRACE(field);
    expect_invalid([&, &image = image] { write_raster_image(dir / "bad.png", image); }, field);
  }
  EXPECT_TRUE(dir.temporaries().empty());
}

}  // namespace
}  // namespace isense::report
