#pragma once
/// Drawable layers shared by the scatter plot and the raster image: point sets (one
/// marker a point) and polylines (open or closed curves), both in world coordinates.
#include <optional>
#include <string>

#include "isense/core/point_set.hpp"
#include "isense/report/figure.hpp"

namespace isense::report {

/// A set of points drawn as markers. Uses the first two columns (x, y) of an N × 2 or
/// N × 3 point set, so 3-D points are drawn as their ground-plane projection.
struct PointLayer {
  std::string name;             ///< legend entry; empty = not in the legend
  core::PointSet points;        ///< N × 2 or N × 3, N ≥ 1, finite
  std::optional<Color> color;   ///< unset = next palette colour
  Marker marker = Marker::kCircle;  ///< kNone is not allowed here
  double marker_scale = 1.0;    ///< relative glyph size, > 0
};

/// A curve through its vertices; closed curves join the last vertex to the first.
struct PolylineLayer {
  std::string name;             ///< legend entry; empty = not in the legend
  core::PointSet vertices;      ///< N × 2 or N × 3, N ≥ 2, finite
  bool closed = false;
  std::optional<Color> color;   ///< unset = next palette colour
  LineStyle style = LineStyle::kSolid;  ///< kNone is not allowed here
  double line_width = 2.0;      ///< relative width, > 0
};

}  // namespace isense::report
