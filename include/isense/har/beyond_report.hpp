#pragma once
/// docs/results/har-beyond.md: every recipe of beyond.hpp in both L1O tracks, the cost
/// table, the best inductive method's confusion matrix and the leakage check.
#include <filesystem>
#include <string>
#include <vector>

#include "isense/har/dataset.hpp"

namespace isense::har {

struct BeyondReportOptions {
  std::vector<std::string> recipes;  ///< empty = beyond_recipes()
  unsigned threads = 0;
  unsigned long long seed = 1;
  std::string data_description;
  std::filesystem::path figure_dir;  ///< confusion-matrix figure; empty = none
  bool progress = true;
};

std::string beyond_report(const Dataset& data, const BeyondReportOptions& options);

}  // namespace isense::har
