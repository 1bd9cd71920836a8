#pragma once
/// Drawing and extent of the point and polyline layers (scatter plots, raster overlays).
#include <vector>

#include "isense/report/overlay.hpp"
#include "report/draw.hpp"

class plstream;

namespace isense::report::detail {

/// Validates layers as "<prefix>.point_sets[i]" and "<prefix>.curves[i]".
void check_layers(const std::vector<PointLayer>& points, const std::vector<PolylineLayer>& curves,
                  const std::string& prefix);

/// Smallest box holding every point and vertex; false when there is none.
bool layers_extent(const std::vector<PointLayer>& points, const std::vector<PolylineLayer>& curves,
                   AxisRange& x, AxisRange& y);

/// Draws curves first, then points, on the current window; unset colours take palette
/// colours in order (curves after point sets). Returns the legend entries of named layers.
std::vector<LegendEntry> draw_layers(plstream& pls, const std::vector<PointLayer>& points,
                                     const std::vector<PolylineLayer>& curves);

}  // namespace isense::report::detail
