#pragma once
/// Confusion-matrix heat maps: rows are true classes, columns predicted classes.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "isense/report/figure.hpp"

namespace isense::report {

/// What each cell says.
enum class CellText {
  kNone,
  kCount,          ///< "37"
  kRowPercent,     ///< "92.5%": share of the true class (recall on the diagonal)
  kCountAndPercent ///< "37\n92.5%" on two lines
};

/// Colour follows the row percentage, so rare classes are as readable as common ones.
/// x_label and y_label default to "predicted class" / "true class" when left empty.
struct ConfusionMatrixPlot : Figure {
  Eigen::MatrixXi counts;               ///< K × K, K ≥ 1, entries ≥ 0
  std::vector<std::string> class_names; ///< K labels, for both rows and columns
  CellText cell_text = CellText::kCountAndPercent;
  ColorMap color_map = ColorMap::kBlues;
  bool color_bar = true;                ///< scale in percent of the row
};

/// Writes the heat map to path (.svg or .png). Throws std::invalid_argument naming the
/// offending field, or std::runtime_error naming the path when it cannot be written.
void write_confusion_matrix(const std::filesystem::path& path, const ConfusionMatrixPlot& plot);

}  // namespace isense::report
