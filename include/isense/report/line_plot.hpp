#pragma once
/// Line plots of named series, optionally on log axes (log-log for Allan deviation
/// curves), with markers, symmetric error bars or a shaded band.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "isense/report/figure.hpp"

namespace isense::report {

/// One curve y(x). The optional error bars and band are drawn in the series colour.
struct LineSeries {
  std::string name;               ///< legend entry; empty = not in the legend
  std::vector<double> x;          ///< N ≥ 1 finite values (> 0 on a log-x axis)
  std::vector<double> y;          ///< N finite values (> 0 on a log-y axis)
  std::vector<double> y_error;    ///< empty, or N finite values ≥ 0: bars y ± y_error
  std::vector<double> band_low;   ///< empty, or N finite values: shaded band bottom …
  std::vector<double> band_high;  ///< … and top (both empty or both of size N)
  std::optional<Color> color;     ///< unset = next palette colour
  LineStyle style = LineStyle::kSolid;
  Marker marker = Marker::kNone;  ///< not both style = kNone and marker = kNone
  double line_width = 2.0;        ///< relative width, > 0
};

struct LinePlot : Figure {
  std::vector<LineSeries> series;     ///< at least one
  bool log_x = false;                 ///< decade axis; all x must be > 0
  bool log_y = false;                 ///< decade axis; all y (and band) must be > 0
  bool grid = true;
  bool legend = true;                 ///< drawn when some series has a name
  LegendPosition legend_position = LegendPosition::kTopRight;
  std::optional<AxisRange> x_range;   ///< unset = data extent (> 0 on a log axis)
  std::optional<AxisRange> y_range;   ///< unset = data extent plus a margin
};

/// Writes the plot to path (.svg or .png). Throws std::invalid_argument naming the
/// offending field, or std::runtime_error naming the path when it cannot be written.
void write_line_plot(const std::filesystem::path& path, const LinePlot& plot);

}  // namespace isense::report
