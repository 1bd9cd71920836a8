// `isense report ...`: figures from files other commands wrote.
#include <fmt/format.h>

#include <fstream>
#include <iostream>

#include "cli_common.hpp"
#include "isense/core/csv.hpp"
#include "isense/core/error.hpp"
#include "isense/report/confusion_matrix.hpp"
#include "isense/report/line_plot.hpp"

namespace isense::cli {
namespace {

struct PlotArgs {
  std::string csv, x, out, title;
  std::vector<std::string> y;
  bool log_x = false, log_y = false, points = false;
};

int column_index(const core::CsvTable& t, const std::string& name, const std::string& file) {
  for (std::size_t c = 0; c < t.header.size(); ++c)
    if (t.header[c] == name) return static_cast<int>(c);
  throw core::InputError(file, 1, name, "no such column in the header");
}

void run_plot(const PlotArgs& a) {
  const core::CsvTable t = core::read_csv(a.csv);
  if (t.header.empty()) throw core::InputError(a.csv, 1, "header", "the CSV needs a header naming its columns");
  const int xc = column_index(t, a.x, a.csv);
  report::LinePlot p;
  p.title = a.title;
  p.x_label = a.x;
  p.log_x = a.log_x;
  p.log_y = a.log_y;
  for (const auto& name : a.y) {
    const int yc = column_index(t, name, a.csv);
    report::LineSeries s;
    s.name = name;
    for (Eigen::Index i = 0; i < t.values.rows(); ++i) {
      s.x.push_back(t.values(i, xc));
      s.y.push_back(t.values(i, yc));
    }
    if (a.points) {
      s.style = report::LineStyle::kNone;
      s.marker = report::Marker::kCircle;
    }
    p.series.push_back(std::move(s));
  }
  if (a.y.size() == 1) p.y_label = a.y.front();
  report::write_line_plot(a.out, p);
}

void run_confusion(const std::string& json_path, const std::string& out) {
  std::ifstream in(json_path);
  if (!in) throw core::InputError(json_path, 0, "", "cannot open file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(json_path, 0, "", std::string("not JSON: ") + e.what());
  }
  if (!j.contains("confusion") || !j["confusion"].is_array() || j["confusion"].empty())
    throw core::InputError(json_path, 0, "confusion", "missing: pass the output of `isense har evaluate --json`");
  const auto& m = j["confusion"];
  const auto k = static_cast<Eigen::Index>(m.size());
  report::ConfusionMatrixPlot p;
  p.counts.resize(k, k);
  for (Eigen::Index r = 0; r < k; ++r) {
    if (!m[static_cast<std::size_t>(r)].is_array() || static_cast<Eigen::Index>(m[static_cast<std::size_t>(r)].size()) != k)
      throw core::InputError(json_path, 0, "confusion", "not a square matrix");
    for (Eigen::Index c = 0; c < k; ++c) {
      const auto& v = m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      if (!v.is_number_integer()) throw core::InputError(json_path, 0, "confusion", "non-integer cell");
      p.counts(r, c) = v.get<int>();
    }
    p.class_names.push_back("A" + std::to_string(r + 1));
  }
  p.title = fmt::format("{} {} ({:.1f} %)", j.value("classifier", ""), j.value("cv", ""), j.value("accuracy", 0.0));
  p.cell_text = report::CellText::kCount;
  p.width_px = 1000;
  p.height_px = 900;
  report::write_confusion_matrix(out, p);
}

}  // namespace

void register_report(CLI::App& root, Context& ctx) {
  auto* rep = root.add_subcommand("report", "Figures (SVG or PNG, by extension) from CSV and JSON results");
  rep->require_subcommand(1);
  auto a = std::make_shared<PlotArgs>();
  auto* plot = rep->add_subcommand("plot", "Line or point plot of CSV columns (e.g. an Allan deviation curve)");
  plot->add_option("--csv", a->csv, "CSV with a header line")->required();
  plot->add_option("--x", a->x, "Column for x")->required();
  plot->add_option("--y", a->y, "Column(s) for y")->required()->delimiter(',');
  plot->add_option("--out", a->out, "Figure file (.svg or .png)")->required();
  plot->add_option("--title", a->title, "Title");
  plot->add_flag("--log-x", a->log_x, "Logarithmic x axis");
  plot->add_flag("--log-y", a->log_y, "Logarithmic y axis");
  plot->add_flag("--points", a->points, "Markers instead of lines");
  on_run(plot, ctx, [a] { run_plot(*a); });
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto* conf = rep->add_subcommand("confusion", "Confusion-matrix heat map from `isense har evaluate --json` output");
  conf->add_option("--in", *in, "Evaluation JSON (from har evaluate --json)")->required();
  conf->add_option("--out", *out, "Figure file (.svg or .png)")->required();
  on_run(conf, ctx, [in, out] { run_confusion(*in, *out); });
}

}  // namespace isense::cli
