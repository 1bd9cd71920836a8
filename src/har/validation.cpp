#include "isense/har/validation.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>

#include "isense/core/error.hpp"

namespace isense::har {

CvScheme parse_cv(const std::string& name) {
  if (name == "rrss") return CvScheme::Rrss;
  if (name == "pfold") return CvScheme::PFold;
  if (name == "l1o") return CvScheme::L1O;
  throw std::invalid_argument("unknown cross-validation scheme '" + name + "' (rrss, pfold, l1o)");
}

std::string cv_name(CvScheme scheme) {
  switch (scheme) {
    case CvScheme::Rrss: return "rrss";
    case CvScheme::PFold: return "pfold";
    case CvScheme::L1O: return "l1o";
  }
  return "?";
}

void CvOptions::Validate() const {
  if (repeats < 1) throw core::OptionError("repeats", "must be >= 1");
  if (folds < 2) throw core::OptionError("folds", "must be >= 2");
  if (!(rrss_train_fraction > 0 && rrss_train_fraction < 1))
    throw core::OptionError("rrss_train_fraction", "must be in (0, 1)");
}

std::vector<Repetition> make_folds(const std::vector<int>& activity, const std::vector<int>& subject,
                                   const CvOptions& options) {
  options.Validate();
  if (activity.size() != subject.size()) throw std::invalid_argument("make_folds: label/subject size mismatch");
  const int n = static_cast<int>(activity.size());
  if (n < 2) throw std::invalid_argument("make_folds: need at least 2 samples");
  std::vector<Repetition> reps;
  if (options.scheme == CvScheme::L1O) {
    const std::set<int> subjects(subject.begin(), subject.end());
    if (subjects.size() < 2) throw std::invalid_argument("L1O needs data from at least 2 subjects");
    Repetition rep;
    for (int s : subjects) {
      Fold f;
      for (int i = 0; i < n; ++i) (subject[static_cast<std::size_t>(i)] == s ? f.test : f.train).push_back(i);
      rep.push_back(std::move(f));
    }
    reps.push_back(std::move(rep));
    return reps;
  }
  std::mt19937_64 rng(options.seed);
  for (int r = 0; r < options.repeats; ++r) {
    Repetition rep;
    if (options.scheme == CvScheme::Rrss) {
      std::map<std::pair<int, int>, std::vector<int>> cells;
      for (int i = 0; i < n; ++i) cells[{activity[static_cast<std::size_t>(i)], subject[static_cast<std::size_t>(i)]}].push_back(i);
      Fold f;
      for (auto& [key, rows] : cells) {
        std::shuffle(rows.begin(), rows.end(), rng);
        const auto n_train = static_cast<std::size_t>(std::lround(options.rrss_train_fraction * static_cast<double>(rows.size())));
        f.train.insert(f.train.end(), rows.begin(), rows.begin() + static_cast<long>(n_train));
        f.test.insert(f.test.end(), rows.begin() + static_cast<long>(n_train), rows.end());
      }
      std::sort(f.train.begin(), f.train.end());
      std::sort(f.test.begin(), f.test.end());
      if (f.test.empty() || f.train.empty()) throw std::invalid_argument("RRSS: too few samples per cell");
      rep.push_back(std::move(f));
    } else {
      if (options.folds > n) throw std::invalid_argument("P-fold: more folds than samples");
      std::vector<int> perm(static_cast<std::size_t>(n));
      std::iota(perm.begin(), perm.end(), 0);
      std::shuffle(perm.begin(), perm.end(), rng);
      for (int p = 0; p < options.folds; ++p) {
        Fold f;
        const int lo = static_cast<int>(static_cast<long long>(n) * p / options.folds);
        const int hi = static_cast<int>(static_cast<long long>(n) * (p + 1) / options.folds);
        for (int k = 0; k < n; ++k) (k >= lo && k < hi ? f.test : f.train).push_back(perm[static_cast<std::size_t>(k)]);
        std::sort(f.train.begin(), f.train.end());
        std::sort(f.test.begin(), f.test.end());
        rep.push_back(std::move(f));
      }
    }
    reps.push_back(std::move(rep));
  }
  return reps;
}

}  // namespace isense::har
