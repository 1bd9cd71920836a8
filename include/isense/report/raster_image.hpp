#pragma once
/// A grid of values (a distance transform, an ultrasonic arc map) shown as an image in
/// world coordinates, with point sets and curves drawn over it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "isense/report/figure.hpp"
#include "isense/report/overlay.hpp"

namespace isense::report {

/// values(r, c) is the square cell [x0 + c·res, x0 + (c+1)·res] × [y0 + r·res,
/// y0 + (r+1)·res]: row 0 is the lowest y, as on a map (y up).
struct RasterImage : Figure {
  Eigen::MatrixXd values;                ///< rows × cols ≥ 1 × 1, finite
  double origin_x = 0.0;                 ///< x0: world x of the left edge of column 0
  double origin_y = 0.0;                 ///< y0: world y of the bottom edge of row 0
  double resolution = 1.0;               ///< res: cell side in world units, > 0
  ColorMap color_map = ColorMap::kGray;
  std::optional<AxisRange> value_range;  ///< colour scale limits; values outside are clamped
  bool color_bar = true;
  std::string color_bar_label;
  std::vector<PointLayer> point_sets;    ///< drawn over the image
  std::vector<PolylineLayer> curves;     ///< drawn over the image, under the points
  bool equal_aspect = true;              ///< square cells look square
  bool legend = true;                    ///< drawn when some layer has a name
  LegendPosition legend_position = LegendPosition::kTopRight;
};

/// Writes the image to path (.svg or .png). Throws std::invalid_argument naming the
/// offending field, or std::runtime_error naming the path when it cannot be written.
/// In SVG every cell becomes a rectangle element, so prefer PNG for large grids.
void write_raster_image(const std::filesystem::path& path, const RasterImage& image);

}  // namespace isense::report
