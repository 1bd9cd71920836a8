#pragma once
/// Support vector machines through LIBSVM (thesis Sec. 4.4.2.6): C-SVC, RBF kernel
/// K(f, f_i) = exp(−ζ|f − f_i|²), ζ = options.svm_gamma, C = options.svm_c.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "isense/har/classifier.hpp"

namespace isense::har {

/// What fit() did.
struct SvmTrainingSummary {
  bool one_vs_one = false;
  /// Support vectors of each binary problem (one-vs-rest: c entries, 0 for a class absent
  /// from the training set) or of the single LIBSVM multiclass model (one-vs-one: 1 entry).
  std::vector<int> support_vectors;
  double seconds = 0.0;  ///< wall time of fit()
};

/// Default (thesis): one versus the rest, c binary problems "class k (+1) vs the others (−1)"
/// trained in parallel; scores(x)_k = the decision value f_k(x) of problem k (LIBSVM's
/// svm_predict_values, sign set so that positive means class k); predict = arg max f_k.
/// A class absent from the training set scores numeric_limits<double>::lowest(), as in the
/// other classifiers, and is never predicted.
/// options.svm_one_vs_one: LIBSVM's own multiclass (one versus one, c(c−1)/2 problems,
/// majority vote); scores(x)_k = the votes of class k; predict = LIBSVM's svm_predict
/// (most votes, ties to the class that appeared first in the training labels).
class Svm final : public Classifier {
 public:
  explicit Svm(const ClassifierOptions& options = {});
  ~Svm() override;
  Svm(Svm&&) noexcept;
  Svm& operator=(Svm&&) noexcept;

  std::string name() const override { return "svm"; }
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) override;
  Eigen::MatrixXd scores(const Eigen::MatrixXd& X) const override;
  Eigen::VectorXi predict(const Eigen::MatrixXd& X) const override;
  void save(std::ostream& out) const override;
  void load(std::istream& in) override;
  std::unique_ptr<Classifier> clone_unfitted() const override;
  int num_classes() const override { return classes_; }
  int num_features() const override { return features_; }

  const SvmTrainingSummary& training_summary() const { return summary_; }
  const ClassifierOptions& options() const { return options_; }
  /// Whether the fitted or loaded model is one-versus-one (a loaded model keeps its own mode).
  bool one_vs_one() const { return one_vs_one_; }

 private:
  struct Models;
  ClassifierOptions options_;
  int classes_ = 0, features_ = 0;
  bool one_vs_one_ = false;
  std::unique_ptr<Models> models_;
  SvmTrainingSummary summary_;
};

}  // namespace isense::har
