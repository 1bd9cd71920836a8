#include "isense/report/bar_chart.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "figure_files.hpp"

namespace isense::report {
namespace {

using testing::expect_figure;
using testing::expect_invalid;
using testing::ScratchDir;

BarChart accuracies() {
  BarChart chart;
  chart.title = "Accuracy per classifier";
  chart.y_label = "accuracy [%]";
  chart.categories = {"BDM", "RBA", "LSM", "k-NN", "DTW", "SVM", "ANN"};
  chart.series = {
      testing::bar_series("RRSS", {99.2, 84.5, 89.6, 98.7, 83.2, 98.8, 96.2},
                          {0.1, 1.2, 0.9, 0.3, 2.1, 0.2, 0.7}),
      testing::bar_series("L1O", {75.8, 57.2, 79.0, 67.6, 57.8, 75.9, 67.6},
                          {9.1, 8.2, 6.5, 10.0, 7.2, 9.8, 8.8}),
  };
  return chart;
}

class BarChartFormat : public ::testing::TestWithParam<std::string> {};

TEST_P(BarChartFormat, WritesGroupedBarsWithErrorBars) {
  ScratchDir dir;
  const auto path = dir / ("bars." + GetParam());
  BarChart chart = accuracies();
  chart.value_labels = true;
  write_bar_chart(path, chart);
  expect_figure(path, 800, 600, "Accuracy per classifier", 14);
}

TEST_P(BarChartFormat, WritesNegativeValuesLongNamesAndNoErrors) {
  ScratchDir dir;
  BarChart chart;
  chart.categories = {"a rather long category name", "another long category name", "x"};
  chart.series = {testing::bar_series("", {-1.0, 2.0, 0.0}, {})};
  chart.series[0].color = Color{10, 20, 30};
  const auto path = dir / ("signed." + GetParam());
  write_bar_chart(path, chart);
  expect_figure(path, 800, 600, "");
}

INSTANTIATE_TEST_SUITE_P(Formats, BarChartFormat, ::testing::ValuesIn(testing::formats()));

TEST(BarChart, RejectsInvalidInput) {
  ScratchDir dir;
  auto with = [](auto change) {
    BarChart chart = accuracies();
    change(chart);
    return chart;
  };
  const std::vector<std::pair<BarChart, std::string>> cases{
      {with([](BarChart& c) { c.categories.clear(); }), "BarChart.categories"},
      {with([](BarChart& c) { c.series.clear(); }), "BarChart.series"},
      {with([](BarChart& c) { c.series[1].values.pop_back(); }), "BarChart.series[1].values"},
      {with([](BarChart& c) { c.series[0].values[2] = std::numeric_limits<double>::quiet_NaN(); }),
       "BarChart.series[0].values[2]"},
      {with([](BarChart& c) { c.series[1].errors[6] = -0.5; }), "BarChart.series[1].errors[6]"},
      {with([](BarChart& c) { c.series[0].errors.resize(3); }), "BarChart.series[0].errors"},
      {with([](BarChart& c) { c.y_range = AxisRange{0.0, std::numeric_limits<double>::infinity()}; }),
       "BarChart.y_range"},
      {with([](BarChart& c) { c.categories[1] = std::string("a\0b", 3); }),
       "BarChart.categories[1]"},
  };
  for (const auto& [chart, field] : cases) {
    SCOPED_TRACE(field);
    expect_invalid([&, &chart = chart] { write_bar_chart(dir / "bad.svg", chart); }, field);
  }
  EXPECT_TRUE(dir.temporaries().empty());
}

}  // namespace
}  // namespace isense::report
