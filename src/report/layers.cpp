#include "report/layers.hpp"

#include <algorithm>

#include <plplot/plstream.h>

#include "report/validate.hpp"

namespace isense::report::detail {

void check_layers(const std::vector<PointLayer>& points, const std::vector<PolylineLayer>& curves,
                  const std::string& prefix) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    check_point_layer(points[i], indexed(prefix + ".point_sets", i));
  }
  for (std::size_t i = 0; i < curves.size(); ++i) {
    check_polyline_layer(curves[i], indexed(prefix + ".curves", i));
  }
}

namespace {

void extend(const core::PointSet& p, bool& any, AxisRange& x, AxisRange& y) {
  if (p.rows() == 0) return;
  const double x0 = p.col(0).minCoeff(), x1 = p.col(0).maxCoeff();
  const double y0 = p.col(1).minCoeff(), y1 = p.col(1).maxCoeff();
  if (!any) {
    x = {x0, x1};
    y = {y0, y1};
    any = true;
    return;
  }
  x = {std::min(x.min, x0), std::max(x.max, x1)};
  y = {std::min(y.min, y0), std::max(y.max, y1)};
}

std::vector<double> column(const core::PointSet& p, Eigen::Index c, bool close) {
  std::vector<double> v(static_cast<std::size_t>(p.rows()));
  for (Eigen::Index r = 0; r < p.rows(); ++r) v[static_cast<std::size_t>(r)] = p(r, c);
  if (close && !v.empty()) v.push_back(v.front());
  return v;
}

}  // namespace

bool layers_extent(const std::vector<PointLayer>& points, const std::vector<PolylineLayer>& curves,
                   AxisRange& x, AxisRange& y) {
  bool any = false;
  for (const PointLayer& l : points) extend(l.points, any, x, y);
  for (const PolylineLayer& l : curves) extend(l.vertices, any, x, y);
  return any;
}

std::vector<LegendEntry> draw_layers(plstream& pls, const std::vector<PointLayer>& points,
                                     const std::vector<PolylineLayer>& curves) {
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const PolylineLayer& l = curves[i];
    const Color color = l.color.value_or(palette_color(points.size() + i));
    const std::vector<double> x = column(l.vertices, 0, l.closed);
    const std::vector<double> y = column(l.vertices, 1, l.closed);
    use_color(pls, color);
    set_line_style(pls, l.style);
    pls.width(page_line_width(l.line_width));
    pls.line(static_cast<PLINT>(x.size()), x.data(), y.data());
    pls.lsty(1);
    if (!l.name.empty()) legend.push_back({l.name, color, l.style, l.line_width});
  }
  std::vector<LegendEntry> point_entries;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PointLayer& l = points[i];
    const Color color = l.color.value_or(palette_color(i));
    use_color(pls, color);
    draw_markers(pls, column(l.points, 0, false), column(l.points, 1, false), l.marker,
                 l.marker_scale);
    if (!l.name.empty()) {
      point_entries.push_back(
          {l.name, color, LineStyle::kNone, 1.0, l.marker, l.marker_scale, false});
    }
  }
  point_entries.insert(point_entries.end(), legend.begin(), legend.end());
  return point_entries;
}

}  // namespace isense::report::detail
