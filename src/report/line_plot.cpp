#include "isense/report/line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <plplot/plstream.h>

#include "report/draw.hpp"
#include "report/plot_session.hpp"
#include "report/validate.hpp"

namespace isense::report {
namespace {

using detail::require;

void validate_series(const LineSeries& s, const std::string& f, const LinePlot& plot) {
  detail::check_text(s.name, f + ".name");
  require(!s.x.empty(), f + ".x", "must not be empty");
  detail::check_size(s.y.size(), s.x.size(), f + ".y", f + ".x");
  detail::check_values(s.x, f + ".x", plot.log_x);
  detail::check_values(s.y, f + ".y", plot.log_y);
  if (!s.y_error.empty()) {
    detail::check_size(s.y_error.size(), s.x.size(), f + ".y_error", f + ".x");
    detail::check_values(s.y_error, f + ".y_error");
    for (std::size_t i = 0; i < s.y_error.size(); ++i) {
      require(s.y_error[i] >= 0.0, detail::indexed(f + ".y_error", i), "must be >= 0");
    }
  }
  require(s.band_low.empty() == s.band_high.empty(), f + ".band_low",
          "band_low and band_high must both be set or both be empty");
  if (!s.band_low.empty()) {
    detail::check_size(s.band_low.size(), s.x.size(), f + ".band_low", f + ".x");
    detail::check_size(s.band_high.size(), s.x.size(), f + ".band_high", f + ".x");
    detail::check_values(s.band_low, f + ".band_low", plot.log_y);
    detail::check_values(s.band_high, f + ".band_high", plot.log_y);
  }
  require(s.style != LineStyle::kNone || s.marker != Marker::kNone, f + ".style",
          "style and marker cannot both be kNone");
  detail::check_relative(s.line_width, f + ".line_width");
}

void validate(const LinePlot& plot) {
  detail::check_figure(plot, "LinePlot");
  require(!plot.series.empty(), "LinePlot.series", "must not be empty");
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    validate_series(plot.series[i], detail::indexed("LinePlot.series", i), plot);
  }
  detail::check_range(plot.x_range, "LinePlot.x_range", plot.log_x);
  detail::check_range(plot.y_range, "LinePlot.y_range", plot.log_y);
}

// Data value → plotted value (decades on a log axis).
double axis_value(double v, bool log) { return log ? std::log10(v) : v; }

std::vector<double> axis_values(const std::vector<double>& v, bool log) {
  std::vector<double> out(v.size());
  std::transform(v.begin(), v.end(), out.begin(), [log](double e) { return axis_value(e, log); });
  return out;
}

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

AxisRange x_window(const LinePlot& plot) {
  if (plot.x_range) return {axis_value(plot.x_range->min, plot.log_x),
                            axis_value(plot.x_range->max, plot.log_x)};
  Extent e;
  for (const LineSeries& s : plot.series) {
    for (double v : s.x) e.add(axis_value(v, plot.log_x));
  }
  return (e.hi > e.lo) ? AxisRange{e.lo, e.hi} : detail::padded(e.lo, e.hi, 0.0);
}

AxisRange y_window(const LinePlot& plot) {
  if (plot.y_range) return {axis_value(plot.y_range->min, plot.log_y),
                            axis_value(plot.y_range->max, plot.log_y)};
  Extent e;
  auto add = [&](double v) {
    if (!plot.log_y || v > 0.0) e.add(axis_value(v, plot.log_y));
  };
  for (const LineSeries& s : plot.series) {
    for (std::size_t i = 0; i < s.y.size(); ++i) {
      add(s.y[i]);
      if (!s.y_error.empty()) {
        add(s.y[i] - s.y_error[i]);
        add(s.y[i] + s.y_error[i]);
      }
      if (!s.band_low.empty()) {
        add(s.band_low[i]);
        add(s.band_high[i]);
      }
    }
  }
  return detail::padded(e.lo, e.hi, 0.05);
}

void draw_band(plstream& pls, const LineSeries& s, Color color, bool log_x, bool log_y) {
  if (s.band_low.empty()) return;
  std::vector<double> x = axis_values(s.x, log_x);
  std::vector<double> y = axis_values(s.band_high, log_y);
  const std::vector<double> low = axis_values(s.band_low, log_y);
  x.insert(x.end(), x.rbegin(), x.rend());
  y.insert(y.end(), low.rbegin(), low.rend());
  detail::use_color(pls, color, 0.22);
  pls.fill(static_cast<PLINT>(x.size()), x.data(), y.data());
}

void draw_error_bars(plstream& pls, const LineSeries& s, const std::vector<double>& x,
                     const AxisRange& window, bool log_y) {
  if (s.y_error.empty()) return;
  std::vector<double> lo(s.y.size()), hi(s.y.size());
  for (std::size_t i = 0; i < s.y.size(); ++i) {
    const double bottom = s.y[i] - s.y_error[i];
    // On a log axis a bar reaching zero or below runs off the bottom of the axes.
    lo[i] = (log_y && bottom <= 0.0) ? window.min - 1.0 : axis_value(bottom, log_y);
    hi[i] = axis_value(s.y[i] + s.y_error[i], log_y);
  }
  pls.lsty(1);
  pls.width(detail::page_line_width(0.6 * s.line_width));
  pls.erry(static_cast<PLINT>(x.size()), x.data(), lo.data(), hi.data());
}

void draw(plstream& pls, const LinePlot& plot) {
  detail::begin_page(pls, plot);
  detail::AxesSpec axes;
  axes.x = x_window(plot);
  axes.y = y_window(plot);
  axes.log_x = plot.log_x;
  axes.log_y = plot.log_y;
  axes.grid = plot.grid;
  detail::draw_axes(pls, plot, axes);
  std::vector<detail::LegendEntry> legend;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const LineSeries& s = plot.series[i];
    const Color color = s.color.value_or(palette_color(i));
    draw_band(pls, s, color, plot.log_x, plot.log_y);
    const std::vector<double> x = axis_values(s.x, plot.log_x);
    const std::vector<double> y = axis_values(s.y, plot.log_y);
    detail::use_color(pls, color);
    draw_error_bars(pls, s, x, axes.y, plot.log_y);
    if (s.style != LineStyle::kNone && x.size() > 1) {
      detail::set_line_style(pls, s.style);
      pls.width(detail::page_line_width(s.line_width));
      pls.line(static_cast<PLINT>(x.size()), x.data(), y.data());
      pls.lsty(1);
    }
    detail::draw_markers(pls, x, y, s.marker, 1.0);
    if (!s.name.empty()) legend.push_back({s.name, color, s.style, s.line_width, s.marker, 1.0});
  }
  if (plot.legend) detail::draw_legend(pls, legend, plot.legend_position);
}

}  // namespace

void write_line_plot(const std::filesystem::path& path, const LinePlot& plot) {
  validate(plot);
  detail::render_to_file(path, plot, [&plot](plstream& pls) { draw(pls, plot); });
}

}  // namespace isense::report
