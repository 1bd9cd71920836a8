#include "isense/report/confusion_matrix.hpp"

#include <gtest/gtest.h>

#include "figure_files.hpp"

namespace isense::report {
namespace {

using testing::expect_figure;
using testing::expect_invalid;
using testing::ScratchDir;

ConfusionMatrixPlot activities(int k) {
  ConfusionMatrixPlot plot;
  plot.title = "Confusion matrix";
  plot.counts.resize(k, k);
  for (int r = 0; r < k; ++r) {
    plot.class_names.push_back("activity " + std::to_string(r + 1));
    for (int c = 0; c < k; ++c) plot.counts(r, c) = (r == c) ? 450 + r : (r * 7 + c) % 5;
  }
  return plot;
}

class ConfusionMatrixFormat : public ::testing::TestWithParam<std::string> {};

TEST_P(ConfusionMatrixFormat, WritesNineteenActivities) {
  ScratchDir dir;
  const auto path = dir / ("cm19." + GetParam());
  ConfusionMatrixPlot plot = activities(19);
  plot.width_px = plot.height_px = 1200;
  write_confusion_matrix(path, plot);
  expect_figure(path, 1200, 1200, "Confusion matrix", 19 * 19);
}

TEST_P(ConfusionMatrixFormat, WritesEveryCellTextModeAndEmptyRows) {
  ScratchDir dir;
  for (CellText mode : {CellText::kNone, CellText::kCount, CellText::kRowPercent}) {
    ConfusionMatrixPlot plot = activities(3);
    plot.counts.row(1).setZero();  // a class never seen: its row is all 0 %
    plot.cell_text = mode;
    plot.color_bar = mode != CellText::kCount;
    plot.color_map = ColorMap::kGray;
    const auto path = dir / ("cm" + std::to_string(static_cast<int>(mode)) + "." + GetParam());
    write_confusion_matrix(path, plot);
    expect_figure(path, 800, 600, "Confusion matrix");
  }
}

TEST_P(ConfusionMatrixFormat, WritesOneClass) {
  ScratchDir dir;
  ConfusionMatrixPlot plot;
  plot.counts = Eigen::MatrixXi::Constant(1, 1, 5);
  plot.class_names = {"only"};
  const auto path = dir / ("one." + GetParam());
  write_confusion_matrix(path, plot);
  expect_figure(path, 800, 600, "");
}

INSTANTIATE_TEST_SUITE_P(Formats, ConfusionMatrixFormat, ::testing::ValuesIn(testing::formats()));

TEST(ConfusionMatrix, RejectsInvalidInput) {
  ScratchDir dir;
  auto with = [](auto change) {
    ConfusionMatrixPlot plot = activities(4);
    change(plot);
    return plot;
  };
  const std::vector<std::pair<ConfusionMatrixPlot, std::string>> cases{
      {with([](ConfusionMatrixPlot& p) { p.counts.resize(0, 0); }), "ConfusionMatrixPlot.counts"},
      {with([](ConfusionMatrixPlot& p) { p.counts = Eigen::MatrixXi::Zero(4, 3); }),
       "ConfusionMatrixPlot.counts"},
      {with([](ConfusionMatrixPlot& p) { p.counts(2, 1) = -1; }), "ConfusionMatrixPlot.counts(2, 1)"},
      {with([](ConfusionMatrixPlot& p) { p.class_names.pop_back(); }),
       "ConfusionMatrixPlot.class_names"},
      {with([](ConfusionMatrixPlot& p) { p.class_names[3] = "\x80"; }),
       "ConfusionMatrixPlot.class_names[3]"},
  };
  for (const auto& [plot, field] : cases) {
    SCOPED_TRACE(field);
    expect_invalid([&, &plot = plot] { write_confusion_matrix(dir / "bad.png", plot); }, field);
  }
  EXPECT_TRUE(dir.temporaries().empty());
}

}  // namespace
}  // namespace isense::report
