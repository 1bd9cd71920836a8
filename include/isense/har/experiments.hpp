#pragma once
/// The experiments of thesis Secs. 4.5.1 and 4.5.3.3–4.5.3.4: sensor subsets (Table 4.13),
/// subject subsets (Tables 4.14–4.15), SFFS's first features (Table 4.10) and PCA's first
/// features (Table 4.11). All in thesis mode: normalization and PCA fitted on each data subset.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "isense/har/evaluation.hpp"

namespace isense::har {

struct ExperimentOptions {
  std::vector<std::string> classifiers;  ///< empty = the thesis's set for the table
  int repeats = 1;        ///< P-fold repetitions per cell (the thesis's tables: 10)
  std::string cv;         ///< subjects: "pfold", "l1o" or empty = both
  int selection_steps = 5;  ///< SFFS / PCA: first N features (Tables 4.10–4.11: 5)
  int selection_folds = 10;  ///< SFFS candidates scored by P-fold with this P
  unsigned long long seed = 1;
  unsigned threads = 0;
  bool progress = true;
};

/// A table of strings ready to print, plus the numbers behind it.
struct ExperimentTable {
  std::string title;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

/// which: "sensors", "subjects", "sffs", "pca". raw: N × 1,170 features.
ExperimentTable run_experiment(const std::string& which, const Eigen::MatrixXd& raw, const Eigen::VectorXi& labels,
                               const std::vector<int>& subjects, const ExperimentOptions& options);

/// Feature columns of the given units (indices into kUnitNames).
std::vector<int> feature_columns_for_units(const std::vector<int>& units);

std::string table_markdown(const ExperimentTable& table);
std::string table_json(const ExperimentTable& table);

}  // namespace isense::har
