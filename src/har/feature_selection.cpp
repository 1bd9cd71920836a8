#include "isense/har/feature_selection.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "har/learn_common.hpp"
#include "isense/core/error.hpp"
#include "isense/core/parallel.hpp"
#include "isense/core/progress.hpp"

namespace isense::har {

void SelectionOptions::Validate() const {
  if (target_size < 1) throw core::OptionError("target_size", "must be ≥ 1");
  if (folds < 2) throw core::OptionError("folds", "must be ≥ 2");
}

namespace {

using Subset = std::vector<int>;

/// State shared by the forward and backward searches.
class Search {
 public:
  Search(int d, const SubsetEvaluator& evaluate, const SelectionOptions& o, SelectionResult& r)
      : d_(d), evaluate_(evaluate), options_(o), r_(r),
        progress_(o.direction == SelectionDirection::kForward ? "SFS" : "SBS",
                  static_cast<std::size_t>(std::abs(
                      (o.direction == SelectionDirection::kForward ? 0 : d) - o.target_size))),
        extreme_(o.direction == SelectionDirection::kForward ? 0 : d) {
    r_.best_accuracy.assign(static_cast<std::size_t>(d) + 1, std::numeric_limits<double>::quiet_NaN());
    r_.best_subset.assign(static_cast<std::size_t>(d) + 1, {});
  }

  /// Evaluates the candidates in parallel; the first best wins (NaN never does, unless all are).
  std::pair<std::size_t, double> best_of(const std::vector<Subset>& candidates) {
    std::vector<double> acc(candidates.size());
    core::parallel_for(candidates.size(), [&](std::size_t i) { acc[i] = evaluate_(candidates[i]); },
                       options_.threads);
    r_.evaluations += static_cast<long long>(candidates.size());
    std::size_t best = 0;
    for (std::size_t i = 1; i < acc.size(); ++i)
      if (!std::isnan(acc[i]) && (std::isnan(acc[best]) || acc[i] > acc[best])) best = i;
    return {best, acc[best]};
  }

  double evaluate_one(const Subset& s) { return best_of({s}).second; }

  /// Whether `acc` beats the best subset of `size` features met so far.
  bool beats(std::size_t size, double acc) const {
    const double b = r_.best_accuracy[size];
    return !std::isnan(acc) && (std::isnan(b) || acc > b);
  }

  /// Records a step to `s` (whose rate is acc) and the per-size best.
  void step(const Subset& s, int feature, bool added, double acc) {
    r_.steps.push_back({feature, added, static_cast<int>(s.size()), acc});
    record(s, acc);
    const int size = static_cast<int>(s.size());
    const bool forward = options_.direction == SelectionDirection::kForward;
    if (forward ? size > extreme_ : size < extreme_) {
      progress_.advance(static_cast<std::size_t>(std::abs(size - extreme_)));
      extreme_ = size;
    }
  }

  void record(const Subset& s, double acc) {
    if (!beats(s.size(), acc)) return;
    r_.best_accuracy[s.size()] = acc;
    r_.best_subset[s.size()] = s;
  }

  /// Floating searches end by a finite argument (each undo strictly raises a per-size best);
  /// this bound only guards against an evaluator that is not a function of the subset.
  bool over_limit() const {
    return r_.steps.size() > 100 * (static_cast<std::size_t>(d_) + 1);
  }

  int d() const { return d_; }
  const SelectionOptions& options() const { return options_; }

 private:
  int d_;
  const SubsetEvaluator& evaluate_;
  const SelectionOptions& options_;
  SelectionResult& r_;
  core::Progress progress_;
  int extreme_;
};

std::vector<char> membership(const Subset& s, int d) {
  std::vector<char> in(static_cast<std::size_t>(d), 0);
  for (const int f : s) in[static_cast<std::size_t>(f)] = 1;
  return in;
}

/// S ∪ {f} for every f ∉ S except `skip`, ascending f. `sorted`: insert in order, else append.
std::vector<Subset> additions(const Subset& s, int d, int skip, bool sorted, std::vector<int>& added) {
  const auto in = membership(s, d);
  std::vector<Subset> out;
  added.clear();
  for (int f = 0; f < d; ++f) {
    if (in[static_cast<std::size_t>(f)] || f == skip) continue;
    Subset t = s;
    t.insert(sorted ? std::lower_bound(t.begin(), t.end(), f) : t.end(), f);
    out.push_back(std::move(t));
    added.push_back(f);
  }
  return out;
}

/// S \ {x} for every x ∈ S except `skip`, in the order of S.
std::vector<Subset> removals(const Subset& s, int skip, std::vector<int>& removed) {
  std::vector<Subset> out;
  removed.clear();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == skip) continue;
    Subset t = s;
    t.erase(t.begin() + static_cast<std::ptrdiff_t>(i));
    out.push_back(std::move(t));
    removed.push_back(s[i]);
  }
  return out;
}

/// Greedy step adding (forward: appended) or removing the best feature; returns the feature.
int greedy_step(Search& search, Subset& s, bool add) {
  std::vector<int> moved;
  const auto cands = add ? additions(s, search.d(), -1, false, moved) : removals(s, -1, moved);
  const auto [i, acc] = search.best_of(cands);
  s = cands[i];
  search.step(s, moved[i], add, acc);
  return moved[i];
}

/// Floating: undo steps (remove when growing, add when shrinking) while that beats the best
/// subset of the resulting size; the feature just moved is not a candidate.
void conditional_steps(Search& search, Subset& s, bool remove, int last, bool sorted) {
  for (;;) {
    if (search.over_limit()) return;
    if (remove ? s.size() < 3 : static_cast<int>(s.size()) > search.d() - 2) return;
    std::vector<int> moved;
    const auto cands = remove ? removals(s, last, moved) : additions(s, search.d(), last, sorted, moved);
    if (cands.empty()) return;
    const auto [i, acc] = search.best_of(cands);
    if (!search.beats(cands[i].size(), acc)) return;
    s = cands[i];
    search.step(s, moved[i], !remove, acc);
  }
}

}  // namespace

SelectionResult select_features(int num_features, const SubsetEvaluator& evaluate,
                                const SelectionOptions& options) {
  options.Validate();
  if (num_features < 1) throw std::invalid_argument("select_features: num_features must be ≥ 1");
  if (options.target_size > num_features)
    throw core::OptionError("target_size", "must be ≤ the number of features (" +
                                               std::to_string(num_features) + ")");
  if (!evaluate) throw std::invalid_argument("select_features: no evaluator");
  const auto t0 = std::chrono::steady_clock::now();
  SelectionResult r;
  Search search(num_features, evaluate, options, r);
  const auto target = static_cast<std::size_t>(options.target_size);
  Subset s;
  if (options.direction == SelectionDirection::kForward) {
    do {
      const int f = greedy_step(search, s, true);
      if (options.floating) conditional_steps(search, s, true, f, false);
    } while (s.size() < target && !search.over_limit());
  } else {
    for (int f = 0; f < num_features; ++f) s.push_back(f);
    search.record(s, search.evaluate_one(s));
    while (s.size() > target && !search.over_limit()) {
      const int f = greedy_step(search, s, false);
      if (options.floating) conditional_steps(search, s, false, f, true);
    }
  }
  r.termination = search.over_limit() && s.size() != target ? SelectionTermination::kStepLimit
                                                            : SelectionTermination::kTargetSize;
  r.selected = r.best_subset[target];
  r.accuracy = r.best_accuracy[target];
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

SelectionResult select_features(const Eigen::MatrixXd& X, const Eigen::VectorXi& y,
                                int num_classes, const Classifier& prototype,
                                const SelectionOptions& options) {
  options.Validate();
  const auto evaluate = cross_validation_evaluator(X, y, num_classes, prototype, options.folds, options.seed);
  return select_features(static_cast<int>(X.cols()), evaluate, options);
}

}  // namespace isense::har
