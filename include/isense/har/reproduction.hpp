#pragma once
/// The Chapter 4 reproduction report (docs/results/har.md): Table 4.2 against the
/// thesis in both modes, and our versions of Tables 4.3–4.15 and Fig. 4.6.
#include <filesystem>
#include <string>
#include <vector>

#include "isense/har/dataset.hpp"

namespace isense::har {

struct ReproductionOptions {
  int repeats = 10;            ///< RRSS / P-fold runs (Sec. 4.5.2: 10)
  int expensive_repeats = 10;  ///< the same for svm, dtw2 and ann
  int experiment_repeats = 1;  ///< P-fold runs per cell of Tables 4.10, 4.11, 4.13–4.15
  std::vector<std::string> only;  ///< sections to run; empty = all
  std::vector<std::string> subject_classifiers = {"bdm", "knn", "svm"};  ///< Tables 4.14–4.15
  std::vector<std::string> sensor_classifiers = {"bdm", "rba", "lsm", "knn", "dtw1", "dtw2", "svm"};
  std::filesystem::path figure_dir;  ///< figures (confusion, ROC); empty = none
  std::string data_description;
  unsigned long long seed = 1;
  unsigned threads = 0;
};

/// Thesis Table 4.2 (RRSS, P-fold, L1O; percent), in classifier_names() order.
struct ThesisRow {
  const char* method;
  double rrss, rrss_std, pfold, pfold_std, l1o;
};
extern const std::vector<ThesisRow> kThesisTable42;

/// Runs the experiments and returns the Markdown report; figures go to figure_dir.
std::string reproduce_report(const Dataset& data, const ReproductionOptions& options);

}  // namespace isense::har
