#pragma once
/// Shrinkage LDA on many subject subsets from one pass over the data: nested
/// cross-validation over subjects refits LDA 64 times per track, and each refit would
/// otherwise recompute a D × D scatter from all rows. Private to har.
#include <Eigen/Core>
#include <vector>

namespace isense::har::detail {

/// A fitted linear rule: scores = ((X − shift) ./ scale) · W + b, rows = log-posteriors up
/// to a per-row constant. scale 0 marks a constant training column (its input is ignored).
struct LinearScores {
  Eigen::RowVectorXd shift, scale;
  Eigen::MatrixXd W;   ///< D × K
  Eigen::RowVectorXd b;
  Eigen::MatrixXd scores(const Eigen::MatrixXd& X) const;
};

/// Holds per group (subject) the within-(group, class) scatter about the (group, class)
/// means, their means and counts. fit() then assembles, for any set of training groups,
/// exactly what Lda (lda.hpp) computes on those rows: z-score with the rows' mean and
/// population standard deviation, pooled within-class covariance S / n, shrinkage
/// (1 − s)Σ + s (tr Σ / D) I, priors n_c / n.
class LdaShrinkagePath {
 public:
  LdaShrinkagePath(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, const std::vector<int>& group,
                   int num_classes, int num_groups, unsigned threads = 0);
  /// One model per shrinkage value, fitted on the rows of `train_groups`.
  std::vector<LinearScores> fit(const std::vector<int>& train_groups, const std::vector<double>& shrinkage) const;

 private:
  int k_ = 0, d_ = 0;
  std::vector<Eigen::MatrixXd> within_;  ///< per group, D × D
  std::vector<Eigen::MatrixXd> mean_;    ///< per group, K × D
  std::vector<Eigen::VectorXd> count_;   ///< per group, K
};

}  // namespace isense::har::detail
