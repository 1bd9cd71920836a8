#pragma once
/// Scatter plots of point sets (maps when equal_aspect is set), with optional curves.
#include <filesystem>
#include <optional>
#include <vector>

#include "isense/report/figure.hpp"
#include "isense/report/overlay.hpp"

namespace isense::report {

struct ScatterPlot : Figure {
  std::vector<PointLayer> point_sets;   ///< at least one
  std::vector<PolylineLayer> curves;    ///< optional, drawn under the points
  bool equal_aspect = false;            ///< one x unit as long as one y unit (maps)
  bool grid = true;
  bool legend = true;                   ///< drawn when some layer has a name
  LegendPosition legend_position = LegendPosition::kTopRight;
  std::optional<AxisRange> x_range;     ///< unset = extent of all layers plus a margin
  std::optional<AxisRange> y_range;
};

/// Writes the plot to path (.svg or .png). Throws std::invalid_argument naming the
/// offending field, or std::runtime_error naming the path when it cannot be written.
void write_scatter_plot(const std::filesystem::path& path, const ScatterPlot& plot);

}  // namespace isense::report
