#pragma once
/// Grouped bar charts with error bars (e.g. accuracy ± std per classifier).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "isense/report/figure.hpp"

namespace isense::report {

/// One bar per category, in a group with the other series' bars for that category.
struct BarSeries {
  std::string name;             ///< legend entry; empty = not in the legend
  std::vector<double> values;   ///< one finite value per category
  std::vector<double> errors;   ///< empty, or one finite value ≥ 0 per category (± bar)
  std::optional<Color> color;   ///< unset = next palette colour
};

struct BarChart : Figure {
  std::vector<std::string> categories;  ///< at least one, the x-axis labels
  std::vector<BarSeries> series;        ///< at least one
  bool value_labels = false;            ///< write each value above its bar
  bool grid = true;                     ///< horizontal grid lines
  bool legend = true;                   ///< drawn when some series has a name
  LegendPosition legend_position = LegendPosition::kTopRight;
  std::optional<AxisRange> y_range;     ///< unset = 0 (or the minimum) to the maximum + margin
};

/// Writes the chart to path (.svg or .png). Throws std::invalid_argument naming the
/// offending field, or std::runtime_error naming the path when it cannot be written.
void write_bar_chart(const std::filesystem::path& path, const BarChart& chart);

}  // namespace isense::report
