#include "isense/report/raster_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <plplot/plstream.h>

#include "report/draw.hpp"
#include "report/layers.hpp"
#include "report/plot_session.hpp"
#include "report/validate.hpp"

namespace isense::report {
namespace {

using detail::require;

void validate(const RasterImage& image) {
  detail::check_figure(image, "RasterImage");
  const Eigen::MatrixXd& v = image.values;
  require(v.rows() >= 1 && v.cols() >= 1, "RasterImage.values", "must have at least one cell");
  for (Eigen::Index c = 0; c < v.cols(); ++c) {
    for (Eigen::Index r = 0; r < v.rows(); ++r) {
      require(std::isfinite(v(r, c)),
              "RasterImage.values(" + std::to_string(r) + ", " + std::to_string(c) + ")",
              "must be finite");
    }
  }
  require(std::isfinite(image.origin_x), "RasterImage.origin_x", "must be finite");
  require(std::isfinite(image.origin_y), "RasterImage.origin_y", "must be finite");
  detail::check_relative(image.resolution, "RasterImage.resolution");
  detail::check_range(image.value_range, "RasterImage.value_range");
  detail::check_text(image.color_bar_label, "RasterImage.color_bar_label");
  detail::check_layers(image.point_sets, image.curves, "RasterImage");
}

AxisRange value_window(const RasterImage& image) {
  if (image.value_range) return *image.value_range;
  const double lo = image.values.minCoeff(), hi = image.values.maxCoeff();
  return (hi > lo) ? AxisRange{lo, hi} : detail::padded(lo, hi, 0.0);
}

// PLplot up to 5.15 spreads an nx × ny array over (nx − 1) × (ny − 1) cells, each
// coloured by its lower-left node; later versions draw nx × ny cells.
bool image_wants_corner_nodes(plstream& pls) {
  char version[80] = "";
  pls.gver(version);
  int major = 0, minor = 0;
  if (std::sscanf(version, "%d.%d", &major, &minor) != 2) return true;
  return major < 5 || (major == 5 && minor <= 15);
}

// The cells as PLplot's data[ix][iy], x across columns, clamped to the colour range.
void draw_cells(plstream& pls, const RasterImage& image, const AxisRange& x, const AxisRange& y,
                const AxisRange& values) {
  const Eigen::Index rows = image.values.rows(), cols = image.values.cols();
  const Eigen::Index extra = image_wants_corner_nodes(pls) ? 1 : 0;
  const Eigen::Index nx = cols + extra, ny = rows + extra;
  std::vector<PLFLT> storage(static_cast<std::size_t>(nx * ny));
  std::vector<const PLFLT*> columns(static_cast<std::size_t>(nx));
  for (Eigen::Index ix = 0; ix < nx; ++ix) {
    PLFLT* column = storage.data() + ix * ny;
    for (Eigen::Index iy = 0; iy < ny; ++iy) {
      column[iy] = std::clamp(image.values(std::min(iy, rows - 1), std::min(ix, cols - 1)),
                              values.min, values.max);
    }
    columns[static_cast<std::size_t>(ix)] = column;
  }
  pls.imagefr(columns.data(), static_cast<PLINT>(nx), static_cast<PLINT>(ny), x.min, x.max,
              y.min, y.max, values.min, values.max, values.min, values.max, nullptr, nullptr);
}

void draw(plstream& pls, const RasterImage& image) {
  detail::begin_page(pls, image);
  const AxisRange cells_x{image.origin_x,
                          image.origin_x + static_cast<double>(image.values.cols()) * image.resolution};
  const AxisRange cells_y{image.origin_y,
                          image.origin_y + static_cast<double>(image.values.rows()) * image.resolution};
  AxisRange x = cells_x, y = cells_y, lx, ly;
  if (detail::layers_extent(image.point_sets, image.curves, lx, ly)) {
    x = {std::min(x.min, lx.min), std::max(x.max, lx.max)};
    y = {std::min(y.min, ly.min), std::max(y.max, ly.max)};
  }
  detail::AxesSpec axes;
  axes.x = x;
  axes.y = y;
  axes.equal_aspect = image.equal_aspect;
  axes.grid = false;
  axes.right_reserve = image.color_bar ? detail::kColorBarReserve : 0.0;
  detail::draw_axes(pls, image, axes);
  const AxisRange values = value_window(image);
  detail::use_color_map(pls, image.color_map);
  draw_cells(pls, image, cells_x, cells_y, values);
  detail::use_black(pls);
  pls.box("bc", 0.0, 0, "bc", 0.0, 0);  // the cells cover the frame drawn by draw_axes
  const auto legend = detail::draw_layers(pls, image.point_sets, image.curves);
  if (image.legend) detail::draw_legend(pls, legend, image.legend_position);
  if (image.color_bar) detail::draw_color_bar(pls, values, image.color_bar_label);
}

}  // namespace

void write_raster_image(const std::filesystem::path& path, const RasterImage& image) {
  validate(image);
  detail::render_to_file(path, image, [&image](plstream& pls) { draw(pls, image); });
}

}  // namespace isense::report
