#include "isense/report/line_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "figure_files.hpp"

namespace isense::report {
namespace {

using testing::expect_figure;
using testing::expect_invalid;
using testing::ScratchDir;

/// An Allan-deviation-like log-log plot using every feature: band, error bars, markers.
LinePlot allan_plot() {
  LinePlot plot;
  plot.title = "Allan deviation";
  plot.x_label = "τ [s]";
  plot.y_label = "σ(τ) [deg/h]";
  plot.log_x = plot.log_y = true;
  for (int k = 0; k < 3; ++k) {
    LineSeries s;
    s.name = "axis " + std::to_string(k);
    for (int i = 0; i < 30; ++i) {
      const double tau = std::pow(10.0, -2.0 + 4.0 * i / 29.0);
      s.x.push_back(tau);
      s.y.push_back((k + 1) * (0.3 / std::sqrt(tau) + 0.01 * std::sqrt(tau)));
    }
    if (k == 0) {
      for (double y : s.y) {
        s.band_low.push_back(0.8 * y);
        s.band_high.push_back(1.2 * y);
      }
    }
    if (k == 1) {
      s.marker = Marker::kCircle;
      s.style = LineStyle::kDashed;
    }
    if (k == 2) {
      s.style = LineStyle::kNone;
      s.marker = Marker::kSquare;
      for (double y : s.y) s.y_error.push_back(1.5 * y);  // reaches below zero
    }
    plot.series.push_back(s);
  }
  return plot;
}

class LinePlotFormat : public ::testing::TestWithParam<std::string> {};

TEST_P(LinePlotFormat, WritesLogLogPlotOfRequestedSize) {
  ScratchDir dir;
  LinePlot plot = allan_plot();
  plot.width_px = 640;
  plot.height_px = 480;
  const auto path = dir / ("allan." + GetParam());
  write_line_plot(path, plot);
  expect_figure(path, 640, 480, "Allan deviation", 3);
  EXPECT_TRUE(dir.temporaries().empty());
}

TEST_P(LinePlotFormat, WritesLinearPlotWithExplicitRanges) {
  ScratchDir dir;
  LinePlot plot;
  plot.title = "a < b & c";  // XML-special characters and PLplot's escape '#'
  plot.x_label = "t [s] #1";
  LineSeries s;
  s.x = {0.0, 1.0, 2.0};
  s.y = {1.0, -1.0, 0.5};
  plot.series = {s};
  plot.x_range = AxisRange{-1.0, 3.0};
  plot.y_range = AxisRange{-2.0, 2.0};
  const auto path = dir / ("linear." + GetParam());
  write_line_plot(path, plot);
  expect_figure(path, 800, 600, "a &lt; b &amp; c");
}

TEST_P(LinePlotFormat, SinglePointSeriesIsDrawn) {
  ScratchDir dir;
  LinePlot plot;
  LineSeries s;
  s.x = {2.0};
  s.y = {3.0};
  s.marker = Marker::kDiamond;
  plot.series = {s};
  const auto path = dir / ("point." + GetParam());
  write_line_plot(path, plot);
  expect_figure(path, 800, 600, "");
}

INSTANTIATE_TEST_SUITE_P(Formats, LinePlotFormat, ::testing::ValuesIn(testing::formats()));

TEST(LinePlot, RejectsInvalidInput) {
  ScratchDir dir;
  const auto path = dir / "bad.png";
  auto with = [](auto change) {
    LinePlot plot = allan_plot();
    change(plot);
    return plot;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<LinePlot, std::string>> cases{
      {with([](LinePlot& p) { p.series.clear(); }), "LinePlot.series"},
      {with([](LinePlot& p) { p.series[1].x.clear(); p.series[1].y.clear(); }),
       "LinePlot.series[1].x"},
      {with([](LinePlot& p) { p.series[0].y.pop_back(); }), "LinePlot.series[0].y"},
      {with([nan](LinePlot& p) { p.series[2].x[4] = nan; }), "LinePlot.series[2].x[4]"},
      {with([](LinePlot& p) { p.series[1].y[3] = std::numeric_limits<double>::infinity(); }),
       "LinePlot.series[1].y[3]"},
      {with([](LinePlot& p) { p.series[1].y[0] = 0.0; }), "LinePlot.series[1].y[0]"},  // log axis
      {with([](LinePlot& p) { p.series[2].y_error[1] = -1.0; }), "LinePlot.series[2].y_error[1]"},
      {with([](LinePlot& p) { p.series[2].y_error.pop_back(); }), "LinePlot.series[2].y_error"},
      {with([](LinePlot& p) { p.series[0].band_high.clear(); }), "LinePlot.series[0].band_low"},
      {with([](LinePlot& p) { p.series[2].marker = Marker::kNone; }), "LinePlot.series[2].style"},
      {with([](LinePlot& p) { p.series[0].line_width = 0.0; }), "LinePlot.series[0].line_width"},
      {with([](LinePlot& p) { p.x_range = AxisRange{2.0, 1.0}; }), "LinePlot.x_range"},
      {with([](LinePlot& p) { p.y_range = AxisRange{0.0, 1.0}; }), "LinePlot.y_range"},
      {with([](LinePlot& p) { p.width_px = 10; }), "LinePlot.width_px"},
      {with([](LinePlot& p) { p.height_px = 100000; }), "LinePlot.height_px"},
      {with([](LinePlot& p) { p.title = "bad \xC3"; }), "LinePlot.title"},
      {with([](LinePlot& p) { p.y_label = "two\nlines"; }), "LinePlot.y_label"},
      {with([](LinePlot& p) { p.series[1].name = "\xFF"; }), "LinePlot.series[1].name"},
  };
  for (const auto& [plot, field] : cases) {
    SCOPED_TRACE(field);
    expect_invalid([&, &plot = plot] { write_line_plot(path, plot); }, field);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(dir.temporaries().empty());
}

TEST(LinePlot, RejectsUnknownExtension) {
  ScratchDir dir;
  expect_invalid([&] { write_line_plot(dir / "plot.pdf", allan_plot()); }, "plot.pdf");
  expect_invalid([&] { write_line_plot(dir / "plot", allan_plot()); }, "path");
}

}  // namespace
}  // namespace isense::report
