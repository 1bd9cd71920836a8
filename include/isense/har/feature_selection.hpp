#pragma once
/// Sequential feature selection, a wrapper around any classifier (thesis Sec. 4.4.1.2,
/// Table 4.10): forward (SFFS in the thesis's naming) and backward (SBFS), each optionally
/// with the floating conditional steps of Pudil, Novovičová & Kittler (1994).
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "isense/har/classifier.hpp"

namespace isense::har {

/// Correct classification rate in [0, 1] of a feature subset (column indices into the full
/// feature matrix). Called concurrently from several threads, so it must be thread-safe.
using SubsetEvaluator = std::function<double(const std::vector<int>& features)>;

enum class SelectionDirection {
  kForward,   ///< start empty, add the feature that maximizes the rate (thesis: SFFS)
  kBackward,  ///< start with all, remove the feature whose removal maximizes it (SBFS)
};

struct SelectionOptions {
  SelectionDirection direction = SelectionDirection::kForward;  ///< Table 4.10 uses forward
  /// Thesis: plain greedy steps ("adds features one at a time"). true = Pudil et al.'s floating
  /// search: after each step, undo earlier choices while that beats the best subset of the
  /// smaller (forward) / larger (backward) size met so far.
  bool floating = false;
  int target_size = 10;  ///< stop at this many features (Sec. 4.5: ~10 give > 95 %)
  int folds = 5;         ///< select_features(X, y, ...): k-fold cross-validation, k ≥ 2
  unsigned long long seed = 1;  ///< fold assignment of select_features(X, y, ...)
  unsigned threads = 0;  ///< parallel candidate evaluations; 0 = core::default_threads()
  void Validate() const;  ///< throws core::OptionError naming the field
};

/// One inclusion or exclusion.
struct SelectionStep {
  int feature = -1;
  bool added = true;
  int size = 0;           ///< subset size after the step
  double accuracy = 0.0;  ///< rate of the subset after the step
};

enum class SelectionTermination {
  kTargetSize,  ///< the subset reached options.target_size
  kStepLimit,   ///< floating search stopped by the safety limit on steps (not expected)
};

struct SelectionResult {
  /// The best subset of target_size features met. Forward: in order of inclusion (for the
  /// plain search, steps[i].feature == selected[i]); backward: ascending.
  std::vector<int> selected;
  double accuracy = 0.0;                ///< rate of `selected`
  std::vector<SelectionStep> steps;     ///< every step, in order (Table 4.10 = steps of plain forward)
  /// Index k = 0..num_features: the best rate and subset of k features met (NaN / empty if none).
  std::vector<double> best_accuracy;
  std::vector<std::vector<int>> best_subset;
  long long evaluations = 0;            ///< calls of the evaluator
  double seconds = 0.0;
  SelectionTermination termination = SelectionTermination::kTargetSize;
};

/// Searches subsets of {0, …, num_features−1}. Ties go to the lowest feature index (forward)
/// or the earliest-selected feature (backward), so the result does not depend on `threads`.
/// Progress (core::Progress) counts steps towards target_size. Evaluator exceptions propagate.
SelectionResult select_features(int num_features, const SubsetEvaluator& evaluate,
                                const SelectionOptions& options = {});

/// Pooled k-fold cross-validation rate of fresh clones of `prototype` (clone_unfitted) on the
/// subset's columns of (X, y): rows are dealt into `folds` parts after a permutation seeded by
/// `seed` (the thesis's P-fold scheme), each part predicted once by a model fitted on the rest.
/// X and y are copied. "Unclassified" (-1) counts as wrong. For speed give the prototype
/// ClassifierOptions::threads = 1: the search already runs candidates in parallel.
SubsetEvaluator cross_validation_evaluator(const Eigen::MatrixXd& X, const Eigen::VectorXi& y,
                                           int num_classes, const Classifier& prototype,
                                           int folds, unsigned long long seed);

/// Rate on (X_val, y_val) of a clone of `prototype` fitted on (X_train, y_train).
SubsetEvaluator holdout_evaluator(const Eigen::MatrixXd& X_train, const Eigen::VectorXi& y_train,
                                  const Eigen::MatrixXd& X_val, const Eigen::VectorXi& y_val,
                                  int num_classes, const Classifier& prototype);

/// select_features with cross_validation_evaluator(X, y, num_classes, prototype,
/// options.folds, options.seed).
SelectionResult select_features(const Eigen::MatrixXd& X, const Eigen::VectorXi& y,
                                int num_classes, const Classifier& prototype,
                                const SelectionOptions& options = {});

}  // namespace isense::har
