#include "isense/har/experiments.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "isense/core/parallel.hpp"
#include "isense/core/progress.hpp"
#include "isense/har/feature_selection.hpp"
#include "isense/har/features.hpp"
#include "har/row_select.hpp"

namespace isense::har {
namespace {

Eigen::MatrixXd columns_of(const Eigen::MatrixXd& m, const std::vector<int>& cols) {
  Eigen::MatrixXd out(m.rows(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t j = 0; j < cols.size(); ++j) out.col(static_cast<Eigen::Index>(j)) = m.col(cols[j]);
  return out;
}

using detail::select_rows;

std::string pct(double v) { return fmt::format("{:.1f}", v); }

EvaluationOptions base_options(const ExperimentOptions& o, CvScheme cv, const std::string& reduce) {
  EvaluationOptions e;
  e.cv.scheme = cv;
  e.cv.repeats = o.repeats;
  e.cv.seed = o.seed;
  e.mode = Mode::Thesis;  // the experiments fit normalization and PCA per data subset, as the thesis
  e.pipeline.reduce = ReduceSpec::parse(reduce);
  e.pipeline.seed = o.seed;
  e.classifier.seed = o.seed;
  e.threads = o.threads;
  e.progress = false;
  return e;
}

/// Thesis mode fits normalization and PCA once on the subset's rows; every classifier and
/// scheme then runs on those features (evaluated with reduce "none": the [0,1] rescaling
/// of already-rescaled features fitted on the same rows is the identity).
Eigen::MatrixXd thesis_features(const Eigen::MatrixXd& raw, int dim) {
  PipelineOptions p;
  p.reduce.kind = ReduceSpec::Kind::Pca;
  p.reduce.dim = std::min<int>(dim, static_cast<int>(raw.cols()));
  p.threads = 1;
  FeaturePipeline pipe(p);
  pipe.fit(raw);
  return pipe.transform(raw);
}

EvaluationOptions on_features(const ExperimentOptions& o, CvScheme cv) {
  EvaluationOptions e = base_options(o, cv, "none");
  e.mode = Mode::Thesis;
  e.pipeline.rescale_reduced = false;
  e.threads = 1;  // callers run subsets in parallel
  return e;
}

std::vector<std::string> or_default(const std::vector<std::string>& given, std::vector<std::string> fallback) {
  return given.empty() ? fallback : given;
}

/// Table 4.13: rows = subsets of the four limb units, columns = without / with torso.
ExperimentTable sensors(const Eigen::MatrixXd& raw, const Eigen::VectorXi& y, const std::vector<int>& subj,
                        const ExperimentOptions& o) {
  const auto cls = or_default(o.classifiers, {"bdm", "rba", "lsm", "knn", "dtw1", "dtw2", "svm"});
  ExperimentTable t;
  t.title = "Table 4.13: sensor combinations, P-fold correct classification (%)";
  t.columns.push_back("sensors used");
  for (const auto& c : cls) t.columns.push_back(c);
  for (const auto& c : cls) t.columns.push_back("+T " + c);
  const std::vector<int> limbs = {1, 2, 3, 4};  // RA, LA, RL, LL in kUnitNames
  // Thesis row order: none, singles, pairs (RA+LA, RL+LL, RA+RL, LA+LL, RA+LL, LA+RL), triples, all.
  const std::vector<std::vector<int>> subsets = {{},        {1},       {2},       {3},       {4},    {1, 2},
                                                 {3, 4},    {1, 3},    {2, 4},    {1, 4},    {2, 3}, {1, 2, 3},
                                                 {1, 2, 4}, {1, 3, 4}, {2, 3, 4}, {1, 2, 3, 4}};
  // Jobs: (subset, with torso); each fits its PCA once and runs every classifier.
  std::vector<std::vector<int>> jobs;
  for (const auto& s : subsets)
    for (int with_t = 0; with_t < 2; ++with_t) {
      std::vector<int> units = s;
      if (with_t) units.insert(units.begin(), 0);
      jobs.push_back(units);
    }
  std::vector<std::vector<std::string>> cells(jobs.size());
  core::Progress progress("sensors", jobs.size());
  core::parallel_for(jobs.size(), [&](std::size_t j) {
    if (jobs[j].empty()) {
      cells[j].assign(cls.size(), "-");
    } else {
      const Eigen::MatrixXd x = thesis_features(columns_of(raw, feature_columns_for_units(jobs[j])), 30);
      for (const auto& c : cls)
        cells[j].push_back(pct(evaluate(x, y, subj, kNumActivities, c, on_features(o, CvScheme::PFold)).accuracy));
    }
    progress.advance();
  }, o.threads);
  for (std::size_t k = 0; k < subsets.size(); ++k) {
    std::string name;
    for (int u : subsets[k]) name += (name.empty() ? "" : "+") + std::string(kUnitNames[static_cast<std::size_t>(u)]);
    std::vector<std::string> row = {name.empty() ? "-" : name};
    for (int with_t = 0; with_t < 2; ++with_t)
      row.insert(row.end(), cells[2 * k + static_cast<std::size_t>(with_t)].begin(), cells[2 * k + static_cast<std::size_t>(with_t)].end());
    t.rows.push_back(row);
  }
  return t;
}

/// Tables 4.14–4.15: all subject subsets, the best per size.
ExperimentTable subjects(const Eigen::MatrixXd& raw, const Eigen::VectorXi& y, const std::vector<int>& subj,
                         const ExperimentOptions& o) {
  const auto cls = or_default(o.classifiers, {"bdm", "knn", "svm"});
  std::vector<std::string> schemes;
  if (o.cv.empty() || o.cv == "pfold") schemes.push_back("pfold");
  if (o.cv.empty() || o.cv == "l1o") schemes.push_back("l1o");
  if (schemes.empty()) throw std::invalid_argument("subjects experiment: cv must be pfold or l1o");
  std::vector<int> present = subj;
  std::sort(present.begin(), present.end());
  present.erase(std::unique(present.begin(), present.end()), present.end());
  const int ns = static_cast<int>(present.size());
  ExperimentTable t;
  t.title = "Tables 4.14-4.15: best subject combinations per size, correct classification (%)";
  t.columns = {"cv", "classifier", "size", "best subjects", "%", "subsets tried"};
  // One job per subject subset: PCA once, then every classifier and scheme.
  const unsigned masks = (1u << ns) - 1;
  struct Cell { int size; std::string label; std::vector<double> acc; };  // acc[scheme * |cls| + c], NaN = n/a
  std::vector<Cell> cells(masks);
  core::Progress progress("subjects", masks);
  core::parallel_for(masks, [&](std::size_t m) {
    const unsigned mask = static_cast<unsigned>(m) + 1;
    Cell& cell = cells[m];
    std::vector<int> chosen;
    for (int k = 0; k < ns; ++k)
      if (mask & (1u << k)) {
        chosen.push_back(present[static_cast<std::size_t>(k)]);
        cell.label += (cell.label.empty() ? "" : ",") + std::to_string(present[static_cast<std::size_t>(k)] + 1);
      }
    cell.size = static_cast<int>(chosen.size());
    std::vector<int> rows;
    for (std::size_t i = 0; i < subj.size(); ++i)
      if (std::find(chosen.begin(), chosen.end(), subj[i]) != chosen.end()) rows.push_back(static_cast<int>(i));
    const Eigen::MatrixXd x = thesis_features(select_rows(raw, rows), 30);
    const Eigen::VectorXi yy = select_rows(y, rows);
    const std::vector<int> ss = select_rows(subj, rows);
    for (const auto& scheme : schemes)
      for (const auto& c : cls)
        cell.acc.push_back(scheme == "l1o" && cell.size < 2
                               ? std::nan("")
                               : evaluate(x, yy, ss, kNumActivities, c, on_features(o, parse_cv(scheme))).accuracy);
    progress.advance();
  }, o.threads);
  for (std::size_t si = 0; si < schemes.size(); ++si)
    for (std::size_t ci = 0; ci < cls.size(); ++ci) {
      std::map<int, std::pair<double, std::string>> best;
      std::map<int, int> tried;
      for (const Cell& cell : cells) {
        const double acc = cell.acc[si * cls.size() + ci];
        if (std::isnan(acc)) continue;
        ++tried[cell.size];
        if (!best.count(cell.size) || acc > best[cell.size].first) best[cell.size] = {acc, cell.label};
      }
      for (const auto& [size, b] : best)
        t.rows.push_back({schemes[si], cls[ci], std::to_string(size), b.second, pct(b.first), std::to_string(tried[size])});
    }
  return t;
}

/// Table 4.10: the first features chosen by sequential forward selection.
ExperimentTable sffs(const Eigen::MatrixXd& raw, const Eigen::VectorXi& y, const ExperimentOptions& o) {
  const auto cls = or_default(o.classifiers, {"bdm", "lsm", "knn"});
  MinMaxScaler scaler;
  scaler.fit(raw);
  const Eigen::MatrixXd x = scaler.transform(raw);
  const auto names = feature_names();
  ExperimentTable t;
  t.title = "Table 4.10: first features selected by SFFS (P-fold rate after each step, %)";
  t.columns = {"classifier", "step", "feature", "%"};
  for (const auto& c : cls) {
    ClassifierOptions copt;
    copt.threads = 1;
    const auto proto = make_classifier(c, copt);
    SelectionOptions sel;
    sel.target_size = o.selection_steps;
    sel.seed = o.seed;
    sel.threads = o.threads;
    const auto eval = cross_validation_evaluator(x, y, kNumActivities, *proto, o.selection_folds, o.seed);
    const SelectionResult r = select_features(static_cast<int>(x.cols()), eval, sel);
    for (std::size_t k = 0; k < r.steps.size(); ++k)
      t.rows.push_back({c, std::to_string(k + 1), names[static_cast<std::size_t>(r.steps[k].feature)],
                        pct(100.0 * r.steps[k].accuracy)});
  }
  return t;
}

/// Table 4.11: the first 1..N PCA features.
ExperimentTable pca(const Eigen::MatrixXd& raw, const Eigen::VectorXi& y, const std::vector<int>& subj,
                    const ExperimentOptions& o) {
  const auto cls = or_default(o.classifiers, {"bdm", "lsm", "knn"});
  ExperimentTable t;
  t.title = "Table 4.11: P-fold correct classification (%) with the first PCA features";
  t.columns = {"no. of features"};
  for (const auto& c : cls) t.columns.push_back(c);
  for (int k = 1; k <= o.selection_steps; ++k) {
    std::vector<std::string> row = {std::to_string(k)};
    for (const auto& c : cls)
      row.push_back(pct(evaluate(raw, y, subj, kNumActivities, c, base_options(o, CvScheme::PFold, "pca:" + std::to_string(k))).accuracy));
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace

std::vector<int> feature_columns_for_units(const std::vector<int>& units) {
  const auto names = feature_names();
  std::vector<int> cols;
  for (std::size_t j = 0; j < names.size(); ++j)
    for (int u : units) {
      if (u < 0 || u >= kNumUnits) throw std::invalid_argument("unit index out of range");
      const std::string prefix = std::string(kUnitNames[static_cast<std::size_t>(u)]) + ".";
      if (names[j].rfind(prefix, 0) == 0) cols.push_back(static_cast<int>(j));
    }
  return cols;
}

ExperimentTable run_experiment(const std::string& which, const Eigen::MatrixXd& raw, const Eigen::VectorXi& labels,
                               const std::vector<int>& subjects_of_rows, const ExperimentOptions& options) {
  if (options.repeats < 1) throw std::invalid_argument("experiment: repeats must be >= 1");
  if (which == "sensors") return sensors(raw, labels, subjects_of_rows, options);
  if (which == "subjects") return subjects(raw, labels, subjects_of_rows, options);
  if (which == "sffs") return sffs(raw, labels, options);
  if (which == "pca") return pca(raw, labels, subjects_of_rows, options);
  throw std::invalid_argument("unknown experiment '" + which + "' (sensors, subjects, sffs, pca)");
}

std::string table_markdown(const ExperimentTable& t) {
  std::string s = "**" + t.title + "**\n\n|";
  for (const auto& c : t.columns) s += " " + c + " |";
  s += "\n|";
  for (std::size_t i = 0; i < t.columns.size(); ++i) s += "---|";
  s += "\n";
  for (const auto& r : t.rows) {
    s += "|";
    for (const auto& v : r) s += " " + v + " |";
    s += "\n";
  }
  return s + "\n";
}

std::string table_json(const ExperimentTable& t) {
  nlohmann::json j{{"title", t.title}, {"columns", t.columns}, {"rows", t.rows}};
  return j.dump();
}

}  // namespace isense::har
