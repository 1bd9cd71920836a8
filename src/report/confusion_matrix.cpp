#include "isense/report/confusion_matrix.hpp"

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

void validate(const ConfusionMatrixPlot& plot) {
  detail::check_figure(plot, "ConfusionMatrixPlot");
  const Eigen::MatrixXi& m = plot.counts;
  require(m.rows() >= 1 && m.rows() == m.cols(), "ConfusionMatrixPlot.counts",
          "must be square with at least one class (is " + std::to_string(m.rows()) + " × " +
              std::to_string(m.cols()) + ")");
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      require(m(r, c) >= 0,
              "ConfusionMatrixPlot.counts(" + std::to_string(r) + ", " + std::to_string(c) + ")",
              "must be >= 0");
    }
  }
  detail::check_size(plot.class_names.size(), static_cast<std::size_t>(m.rows()),
                     "ConfusionMatrixPlot.class_names", "ConfusionMatrixPlot.counts (rows)");
  for (std::size_t i = 0; i < plot.class_names.size(); ++i) {
    detail::check_text(plot.class_names[i], detail::indexed("ConfusionMatrixPlot.class_names", i));
  }
}

// Share of the true class (row) in [0, 1]; an empty row is all zero.
double row_share(const Eigen::MatrixXi& m, Eigen::Index r, Eigen::Index c) {
  const double total = static_cast<double>(m.row(r).cast<long long>().sum());
  return total > 0.0 ? m(r, c) / total : 0.0;
}

std::vector<std::string> cell_lines(const ConfusionMatrixPlot& plot, Eigen::Index r,
                                    Eigen::Index c) {
  char percent[32];
  std::snprintf(percent, sizeof percent, "%.1f%%", 100.0 * row_share(plot.counts, r, c));
  const std::string count = std::to_string(plot.counts(r, c));
  switch (plot.cell_text) {
    case CellText::kNone: return {};
    case CellText::kCount: return {count};
    case CellText::kRowPercent: return {percent};
    case CellText::kCountAndPercent: return {count, percent};
  }
  return {};
}

// Physical side of one cell, once the viewport is set.
double cell_mm(plstream& pls, Eigen::Index k) {
  PLFLT x0 = 0, x1 = 0, y0 = 0, y1 = 0, px0 = 0, px1 = 0, py0 = 0, py1 = 0;
  pls.gvpd(x0, x1, y0, y1);
  pls.gspa(px0, px1, py0, py1);
  return (x1 - x0) * (px1 - px0) / static_cast<double>(k);
}

void draw_cells(plstream& pls, const ConfusionMatrixPlot& plot) {
  const Eigen::Index k = plot.counts.rows();
  const double side = cell_mm(pls, k);
  // Shrink the text until the widest cell text ("100.0%") and two lines fit in a cell.
  const double chr = detail::text_height_mm(pls);
  const double widest = 1.35 * detail::text_width_mm(pls, "100.0%");  // digits are wide
  const double fit = std::min({1.0, 0.85 * side / widest,
                               0.9 * side / (2.4 * chr)});
  detail::scale_text(pls, fit);
  const double line = 1.3 * chr * fit / side;  // one text line in cell units
  for (Eigen::Index r = 0; r < k; ++r) {
    for (Eigen::Index c = 0; c < k; ++c) {
      const double share = row_share(plot.counts, r, c);
      const double x0 = static_cast<double>(c), y0 = static_cast<double>(k - 1 - r);
      std::array<PLFLT, 4> xs{x0, x0 + 1.0, x0 + 1.0, x0};
      std::array<PLFLT, 4> ys{y0, y0, y0 + 1.0, y0 + 1.0};
      pls.col1(share);
      pls.fill(4, xs.data(), ys.data());
      const Color bg = detail::color_map_at(plot.color_map, share);
      const double luminance = 0.2126 * bg.r + 0.7152 * bg.g + 0.0722 * bg.b;
      detail::use_color(pls, luminance < 128.0 ? Color{255, 255, 255} : Color{0, 0, 0});
      const std::vector<std::string> lines = cell_lines(plot, r, c);
      for (std::size_t i = 0; i < lines.size(); ++i) {
        const double offset = (0.5 * static_cast<double>(lines.size() - 1) - static_cast<double>(i)) * line;
        pls.ptex(x0 + 0.5, y0 + 0.5 + offset, 1.0, 0.0, 0.5, lines[i].c_str());
      }
    }
  }
  detail::scale_text(pls, 1.0);
}

void draw_class_names(plstream& pls, const ConfusionMatrixPlot& plot, bool vertical_x) {
  const auto k = static_cast<double>(plot.class_names.size());
  detail::use_black(pls);
  for (std::size_t i = 0; i < plot.class_names.size(); ++i) {
    const std::string name = detail::plain_text(plot.class_names[i]);
    const double pos = (static_cast<double>(i) + 0.5) / k;
    if (vertical_x) {
      pls.mtex("bv", 0.7, pos, 1.0, name.c_str());
    } else {
      pls.mtex("b", 1.4, pos, 0.5, name.c_str());
    }
    pls.mtex("lv", 0.7, 1.0 - pos, 1.0, name.c_str());
  }
}

void draw(plstream& pls, const ConfusionMatrixPlot& plot) {
  detail::begin_page(pls, plot);
  Figure frame = plot;
  if (frame.x_label.empty()) frame.x_label = "predicted class";
  if (frame.y_label.empty()) frame.y_label = "true class";
  const auto k = static_cast<double>(plot.counts.rows());
  const double chr = detail::text_height_mm(pls);
  double widest = 0.0;
  for (const std::string& name : plot.class_names) {
    widest = std::max(widest, detail::text_width_mm(pls, name));
  }
  // Column names turn vertical when they would not fit under their column.
  PLFLT px0 = 0, px1 = 0, py0 = 0, py1 = 0;
  pls.gspa(px0, px1, py0, py1);
  const double column_guess = 0.6 * std::min(px1 - px0, py1 - py0) / k;
  const bool vertical_x = widest > 0.9 * column_guess;
  detail::AxesSpec axes;
  axes.x = {0.0, k};
  axes.y = {0.0, k};
  axes.equal_aspect = true;
  axes.grid = false;
  axes.numeric_x = axes.numeric_y = false;
  axes.left_extra_mm = widest + chr;
  axes.bottom_extra_mm = vertical_x ? widest + 0.5 * chr : 1.5 * chr;
  axes.right_reserve = plot.color_bar ? detail::kColorBarReserve : 0.0;
  detail::use_color_map(pls, plot.color_map);
  detail::draw_axes(pls, frame, axes);
  draw_cells(pls, plot);
  detail::use_black(pls);
  pls.box("bc", 0.0, 0, "bc", 0.0, 0);
  draw_class_names(pls, plot, vertical_x);
  if (plot.color_bar) detail::draw_color_bar(pls, {0.0, 100.0}, "% of the true class");
}

}  // namespace

void write_confusion_matrix(const std::filesystem::path& path, const ConfusionMatrixPlot& plot) {
  validate(plot);
  detail::render_to_file(path, plot, [&plot](plstream& pls) { draw(pls, plot); });
}

}  // namespace isense::report
