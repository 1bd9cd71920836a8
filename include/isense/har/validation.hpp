#pragma once
/// Cross-validation schemes of thesis Secs. 4.4.3 and 4.5.2.
#include <string>
#include <vector>

namespace isense::har {

enum class CvScheme { Rrss, PFold, L1O };
/// "rrss", "pfold", "l1o"; throws std::invalid_argument otherwise.
CvScheme parse_cv(const std::string& name);
std::string cv_name(CvScheme scheme);

struct Fold {
  std::vector<int> train, test;  ///< row indices into the data set
};

/// One repetition = the folds whose test sets together make one accuracy figure.
using Repetition = std::vector<Fold>;

struct CvOptions {
  CvScheme scheme = CvScheme::PFold;
  int repeats = 10;              ///< RRSS and P-fold: 10 runs (Sec. 4.5.2); L1O: always 1
  int folds = 10;                ///< P = 10 (Sec. 4.5.2)
  double rrss_train_fraction = 2.0 / 3.0;  ///< 40 of 60 per activity and subject (Sec. 4.5.2)
  unsigned long long seed = 1;
  void Validate() const;
};

/// RRSS: within every (activity, subject) cell, a random 2/3 trains and 1/3 tests
/// (40/20 of 60). P-fold: a random partition of all rows into P near-equal parts,
/// regardless of subject or class. L1O: one fold per subject. Deterministic in seed.
std::vector<Repetition> make_folds(const std::vector<int>& activity, const std::vector<int>& subject,
                                   const CvOptions& options);

}  // namespace isense::har
