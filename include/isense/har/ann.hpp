#pragma once
/// Three-layer sigmoid network trained by online back-propagation (thesis Sec. 4.4.2.7).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "isense/har/classifier.hpp"

namespace isense::har {

/// Why training stopped.
enum class AnnTermination {
  kNotTrained,   ///< fit() has not run (or the model was loaded)
  kTargetError,  ///< the epoch's mean error (Eq. 4.3) reached options.ann_target_error
  kMaxEpochs,    ///< options.ann_max_epochs epochs ran without reaching it
};

/// "not_trained", "target_error", "max_epochs".
const char* to_string(AnnTermination t);

/// What fit() did.
struct AnnTrainingSummary {
  int epochs = 0;                   ///< epochs run
  double final_error = 0.0;         ///< Eq. 4.3 of the last epoch
  AnnTermination termination = AnnTermination::kNotTrained;
  std::vector<double> epoch_error;  ///< Eq. 4.3 after each epoch
  double seconds = 0.0;             ///< wall time of fit()
};

/// D–H–c network, D = the data's dimension, H = options.ann_hidden, c = num_classes; a bias
/// neuron of value 1 in the input and hidden layers; g(x) = 1/(1+e^−x) in hidden and output
/// layers; one-hot targets. Weights start U[0, ann_init_max] (seeded by options.seed) and are
/// updated after every pattern, the patterns presented in a fresh seeded random order each
/// epoch, until Eq. 4.3 ≤ ann_target_error or ann_max_epochs.
class Ann final : public Classifier {
 public:
  explicit Ann(const ClassifierOptions& options = {});

  std::string name() const override { return "ann"; }
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) override;
  /// N × c network outputs, each in (0, 1).
  Eigen::MatrixXd scores(const Eigen::MatrixXd& X) const override;
  /// classify_output() of each row of scores(): arg max, or -1 ("unclassified").
  Eigen::VectorXi predict(const Eigen::MatrixXd& X) const override;
  void save(std::ostream& out) const override;
  void load(std::istream& in) override;
  std::unique_ptr<Classifier> clone_unfitted() const override;
  int num_classes() const override { return classes_; }
  int num_features() const override { return inputs_; }

  const AnnTrainingSummary& training_summary() const { return summary_; }
  const ClassifierOptions& options() const { return options_; }

  /// ½ Σ_k (t_k − o_k)² against the one-hot target of class k: one pattern's term of Eq. 4.3.
  static double target_error(const Eigen::Ref<const Eigen::RowVectorXd>& outputs, int k);
  /// The thesis's test rule: a vector is classified only if this error is below the threshold
  /// (0.25). Returns the arg max k of the outputs when target_error(outputs, k) < threshold,
  /// else -1. For threshold ≤ 0.25 this equals "correct iff the error against the true class's
  /// target is below the threshold" (see docs/har_learning.md).
  static int classify_output(const Eigen::Ref<const Eigen::RowVectorXd>& outputs, double threshold);

 private:
  void check_fitted(const char* what) const;

  ClassifierOptions options_;
  int inputs_ = 0, hidden_ = 0, classes_ = 0;
  std::vector<double> w_hidden_;  ///< hidden_ × (inputs_+1), row-major, bias weight last
  std::vector<double> w_output_;  ///< classes_ × (hidden_+1), row-major, bias weight last
  AnnTrainingSummary summary_;
};

}  // namespace isense::har
