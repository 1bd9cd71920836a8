#include "isense/report/scatter_plot.hpp"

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

PointSet circle(int n, double radius, bool three_d = false) {
  PointSet p(n, three_d ? 3 : 2);
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * M_PI * i / n;
    p(i, 0) = radius * std::cos(t);
    p(i, 1) = 0.5 * radius * std::sin(t);
    if (three_d) p(i, 2) = 1.0;
  }
  return p;
}

/// A map: two point sets (one 3-D), a single point, an open and a closed curve.
ScatterPlot map_plot() {
  ScatterPlot plot;
  plot.title = "Room map";
  plot.x_label = "x [m]";
  plot.y_label = "y [m]";
  plot.equal_aspect = true;
  PointLayer walls = testing::points_layer("wall points", circle(120, 3.0));
  PointLayer arcs = testing::points_layer("arc points", circle(40, 2.0, true));
  arcs.color = Color{200, 0, 0};
  arcs.marker = Marker::kTriangle;
  arcs.marker_scale = 1.5;
  PointLayer sensor = testing::points_layer("", PointSet::Zero(1, 2));
  sensor.color = Color{0, 0, 0};
  sensor.marker = Marker::kCross;
  sensor.marker_scale = 2.0;
  PolylineLayer fit = testing::curve_layer("fitted ellipse", circle(100, 3.0), true);
  PolylineLayer path = testing::curve_layer("path", circle(10, 1.0), false);
  path.style = LineStyle::kDashDot;
  path.line_width = 1.0;
  plot.point_sets = {walls, arcs, sensor};
  plot.curves = {fit, path};
  return plot;
}

class ScatterPlotFormat : public ::testing::TestWithParam<std::string> {};

TEST_P(ScatterPlotFormat, WritesMapWithEqualAspect) {
  ScratchDir dir;
  const auto path = dir / ("map." + GetParam());
  write_scatter_plot(path, map_plot());
  expect_figure(path, 800, 600, "Room map", 5);
}

TEST_P(ScatterPlotFormat, WritesPointsOnALine) {
  // A zero-height extent must still give a valid window.
  ScratchDir dir;
  ScatterPlot plot;
  plot.width_px = 300;
  plot.height_px = 900;
  PointSet p(3, 2);
  p << 0, 1, 1, 1, 2, 1;
  plot.point_sets = {testing::points_layer("", p)};
  const auto path = dir / ("flat." + GetParam());
  write_scatter_plot(path, plot);
  expect_figure(path, 300, 900, "");
}

INSTANTIATE_TEST_SUITE_P(Formats, ScatterPlotFormat, ::testing::ValuesIn(testing::formats()));

TEST(ScatterPlot, RejectsInvalidInput) {
  ScratchDir dir;
  auto with = [](auto change) {
    ScatterPlot plot = map_plot();
    change(plot);
    return plot;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<ScatterPlot, std::string>> cases{
      {with([](ScatterPlot& p) { p.point_sets.clear(); }), "ScatterPlot.point_sets"},
      {with([](ScatterPlot& p) { p.point_sets[0].points = PointSet(0, 2); }),
       "ScatterPlot.point_sets[0].points"},
      {with([](ScatterPlot& p) { p.point_sets[1].points = PointSet::Zero(4, 1); }),
       "ScatterPlot.point_sets[1].points"},
      {with([nan](ScatterPlot& p) { p.point_sets[1].points(3, 1) = nan; }),
       "ScatterPlot.point_sets[1].points(3, 1)"},
      {with([](ScatterPlot& p) { p.point_sets[2].marker = Marker::kNone; }),
       "ScatterPlot.point_sets[2].marker"},
      {with([](ScatterPlot& p) { p.point_sets[0].marker_scale = -1.0; }),
       "ScatterPlot.point_sets[0].marker_scale"},
      {with([](ScatterPlot& p) { p.curves[1].vertices = PointSet::Zero(1, 2); }),
       "ScatterPlot.curves[1].vertices"},
      {with([](ScatterPlot& p) { p.curves[0].style = LineStyle::kNone; }),
       "ScatterPlot.curves[0].style"},
      {with([](ScatterPlot& p) { p.y_range = AxisRange{1.0, 1.0}; }), "ScatterPlot.y_range"},
  };
  for (const auto& [plot, field] : cases) {
    SCOPED_TRACE(field);
    expect_invalid([&, &plot = plot] { write_scatter_plot(dir / "bad.svg", plot); }, field);
  }
  EXPECT_TRUE(dir.temporaries().empty());
}

}  // namespace
}  // namespace isense::report
