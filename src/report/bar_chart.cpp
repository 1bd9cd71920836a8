#include "isense/report/bar_chart.hpp"

#include <algorithm>
#include <array>
#include <cstdio>

#include <plplot/plstream.h>

#include "report/draw.hpp"
#include "report/plot_session.hpp"
#include "report/validate.hpp"

namespace isense::report {
namespace {

using detail::require;

constexpr double kGroupWidth = 0.8;  // of one category slot

void validate(const BarChart& chart) {
  detail::check_figure(chart, "BarChart");
  require(!chart.categories.empty(), "BarChart.categories", "must not be empty");
  for (std::size_t i = 0; i < chart.categories.size(); ++i) {
    detail::check_text(chart.categories[i], detail::indexed("BarChart.categories", i));
  }
  require(!chart.series.empty(), "BarChart.series", "must not be empty");
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    const BarSeries& s = chart.series[i];
    const std::string f = detail::indexed("BarChart.series", i);
    detail::check_text(s.name, f + ".name");
    detail::check_size(s.values.size(), chart.categories.size(), f + ".values",
                       "BarChart.categories");
    detail::check_values(s.values, f + ".values");
    if (!s.errors.empty()) {
      detail::check_size(s.errors.size(), chart.categories.size(), f + ".errors",
                         "BarChart.categories");
      detail::check_values(s.errors, f + ".errors");
      for (std::size_t k = 0; k < s.errors.size(); ++k) {
        require(s.errors[k] >= 0.0, detail::indexed(f + ".errors", k), "must be >= 0");
      }
    }
  }
  detail::check_range(chart.y_range, "BarChart.y_range");
}

double error_of(const BarSeries& s, std::size_t k) { return s.errors.empty() ? 0.0 : s.errors[k]; }

AxisRange y_window(const BarChart& chart) {
  if (chart.y_range) return *chart.y_range;
  double lo = 0.0, hi = 0.0;
  for (const BarSeries& s : chart.series) {
    for (std::size_t k = 0; k < s.values.size(); ++k) {
      lo = std::min(lo, s.values[k] - error_of(s, k));
      hi = std::max(hi, s.values[k] + error_of(s, k));
    }
  }
  if (!(hi > lo)) return {0.0, 1.0};
  const double pad = (chart.value_labels ? 0.12 : 0.05) * (hi - lo);
  return {lo < 0.0 ? lo - pad : lo, hi > 0.0 ? hi + pad : hi};
}

// One world y unit in mm, once the viewport is set.
double y_mm_per_unit(plstream& pls) {
  PLFLT x0 = 0, x1 = 0, y0 = 0, y1 = 0, px0 = 0, px1 = 0, py0 = 0, py1 = 0, wx0 = 0, wx1 = 0,
        wy0 = 0, wy1 = 0;
  pls.gvpd(x0, x1, y0, y1);
  pls.gspa(px0, px1, py0, py1);
  pls.gvpw(wx0, wx1, wy0, wy1);
  return (y1 - y0) * (py1 - py0) / (wy1 - wy0);
}

void draw_bar(plstream& pls, double left, double width, double value, Color color) {
  std::array<PLFLT, 5> xs{left, left + width, left + width, left, left};
  std::array<PLFLT, 5> ys{0.0, 0.0, value, value, 0.0};
  detail::use_color(pls, color);
  pls.fill(4, xs.data(), ys.data());
  detail::use_black(pls);
  pls.width(detail::page_line_width(0.6));
  pls.line(5, xs.data(), ys.data());
}

void draw_series(plstream& pls, const BarChart& chart, std::size_t i, double label_offset) {
  const BarSeries& s = chart.series[i];
  const Color color = s.color.value_or(palette_color(i));
  const double width = kGroupWidth / static_cast<double>(chart.series.size());
  for (std::size_t k = 0; k < s.values.size(); ++k) {
    const double left = static_cast<double>(k) + 0.5 * (1.0 - kGroupWidth) +
                        static_cast<double>(i) * width;
    const double centre = left + 0.5 * width, v = s.values[k], e = error_of(s, k);
    draw_bar(pls, left, width, v, color);
    if (e > 0.0) {
      PLFLT x = centre, lo = v - e, hi = v + e;
      pls.width(detail::page_line_width(1.0));
      pls.erry(1, &x, &lo, &hi);
    }
    if (chart.value_labels) {
      char text[32];
      std::snprintf(text, sizeof text, "%.3g", v);
      const double y = v >= 0.0 ? v + e + label_offset : v - e - label_offset;
      pls.ptex(centre, y, 1.0, 0.0, 0.5, text);
    }
  }
}

void draw_category_names(plstream& pls, const BarChart& chart, bool vertical) {
  const auto k = static_cast<double>(chart.categories.size());
  for (std::size_t i = 0; i < chart.categories.size(); ++i) {
    const std::string name = detail::plain_text(chart.categories[i]);
    const double pos = (static_cast<double>(i) + 0.5) / k;
    if (vertical) {
      pls.mtex("bv", 0.7, pos, 1.0, name.c_str());
    } else {
      pls.mtex("b", 1.4, pos, 0.5, name.c_str());
    }
  }
}

void draw(plstream& pls, const BarChart& chart) {
  detail::begin_page(pls, chart);
  const auto k = static_cast<double>(chart.categories.size());
  const double chr = detail::text_height_mm(pls);
  double widest = 0.0;
  for (const std::string& name : chart.categories) {
    widest = std::max(widest, detail::text_width_mm(pls, name));
  }
  PLFLT px0 = 0, px1 = 0, py0 = 0, py1 = 0;
  pls.gspa(px0, px1, py0, py1);
  const bool vertical = widest > 0.9 * 0.75 * (px1 - px0) / k;
  detail::AxesSpec axes;
  axes.x = {0.0, k};
  axes.y = y_window(chart);
  axes.grid = chart.grid;
  axes.numeric_x = false;
  axes.bottom_extra_mm = vertical ? widest + 0.5 * chr : 1.5 * chr;
  detail::draw_axes(pls, chart, axes);
  const double label_offset = 0.7 * chr / y_mm_per_unit(pls);
  for (std::size_t i = 0; i < chart.series.size(); ++i) draw_series(pls, chart, i, label_offset);
  detail::use_black(pls);
  if (axes.y.min < 0.0 && axes.y.max > 0.0) {
    std::array<PLFLT, 2> xs{0.0, k}, ys{0.0, 0.0};
    pls.line(2, xs.data(), ys.data());
  }
  draw_category_names(pls, chart, vertical);
  std::vector<detail::LegendEntry> legend;
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    const BarSeries& s = chart.series[i];
    if (s.name.empty()) continue;
    legend.push_back({s.name, s.color.value_or(palette_color(i)), LineStyle::kNone, 1.0,
                      Marker::kNone, 1.0, true});
  }
  if (chart.legend) detail::draw_legend(pls, legend, chart.legend_position);
}

}  // namespace

void write_bar_chart(const std::filesystem::path& path, const BarChart& chart) {
  validate(chart);
  detail::render_to_file(path, chart, [&chart](plstream& pls) { draw(pls, chart); });
}

}  // namespace isense::report
