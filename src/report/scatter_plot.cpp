#include "isense/report/scatter_plot.hpp"

#include <plplot/plstream.h>

#include "report/draw.hpp"
#include "report/layers.hpp"
#include "report/plot_session.hpp"
#include "report/validate.hpp"

namespace isense::report {
namespace {

void validate(const ScatterPlot& plot) {
  detail::check_figure(plot, "ScatterPlot");
  detail::require(!plot.point_sets.empty(), "ScatterPlot.point_sets", "must not be empty");
  detail::check_layers(plot.point_sets, plot.curves, "ScatterPlot");
  detail::check_range(plot.x_range, "ScatterPlot.x_range");
  detail::check_range(plot.y_range, "ScatterPlot.y_range");
}

void draw(plstream& pls, const ScatterPlot& plot) {
  detail::begin_page(pls, plot);
  AxisRange x, y;
  detail::layers_extent(plot.point_sets, plot.curves, x, y);
  detail::AxesSpec axes;
  axes.x = plot.x_range.value_or(detail::padded(x.min, x.max, 0.05));
  axes.y = plot.y_range.value_or(detail::padded(y.min, y.max, 0.05));
  axes.equal_aspect = plot.equal_aspect;
  axes.grid = plot.grid;
  detail::draw_axes(pls, plot, axes);
  const auto legend = detail::draw_layers(pls, plot.point_sets, plot.curves);
  if (plot.legend) detail::draw_legend(pls, legend, plot.legend_position);
}

}  // namespace

void write_scatter_plot(const std::filesystem::path& path, const ScatterPlot& plot) {
  validate(plot);
  detail::render_to_file(path, plot, [&plot](plstream& pls) { draw(pls, plot); });
}

}  // namespace isense::report
