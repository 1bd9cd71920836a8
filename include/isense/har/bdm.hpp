#pragma once
/// Bayesian decision making (thesis Sec. 4.4.2.1): Gaussian class-conditional densities.
#include <Eigen/Core>
#include <vector>

#include "isense/har/classifier.hpp"

namespace isense::har {

/// Each class c is modelled as N(μ_c, Σ_c) with the maximum-likelihood mean and covariance
/// (1/N_c normalisation) of its training vectors; priors are equal, so the MAP rule picks
/// the largest log-likelihood. scores() = log N(x; μ_c, Σ_c).
///
/// Where the thesis is silent (docs/har_classifiers.md):
/// - A covariance whose Cholesky factorisation fails, or has a pivot L_ii² below
///   100·D·ε·trace(Σ_c) (indistinguishable from round-off), gets
///   ridge = max(bdm_ridge·trace(Σ_c)/D, that pivot floor) added to its diagonal; the ridge
///   grows ×10 until the factor is accepted. A class whose samples are all equal uses the
///   pooled training scatter trace/D (or 1) instead of its own zero trace.
/// - A class without training samples scores numeric_limits<double>::lowest() and is never
///   predicted; present classes' log-likelihoods are floored at lowest()/2.
class Bdm final : public Classifier {
 public:
  explicit Bdm(const ClassifierOptions& options = {});
  std::string name() const override { return "bdm"; }
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) override;
  /// N × num_classes log-likelihoods.
  Eigen::MatrixXd scores(const Eigen::MatrixXd& X) const override;
  void save(std::ostream& out) const override;
  void load(std::istream& in) override;
  std::unique_ptr<Classifier> clone_unfitted() const override;
  int num_classes() const override { return static_cast<int>(means_.rows()); }
  int num_features() const override { return static_cast<int>(means_.cols()); }

  /// num_classes × D ML means (zero rows for absent classes).
  const Eigen::MatrixXd& means() const { return means_; }
  /// Training samples per class.
  const Eigen::VectorXi& counts() const { return counts_; }
  /// Ridge added to each class's covariance diagonal (0 = none needed).
  const Eigen::VectorXd& ridges() const { return ridges_; }
  /// Lower Cholesky factor of class c's (regularised) covariance; empty for absent classes.
  const Eigen::MatrixXd& cholesky(int c) const { return chol_[static_cast<std::size_t>(c)]; }

 private:
  void finish_model();
  ClassifierOptions options_;
  Eigen::MatrixXd means_;
  Eigen::VectorXi counts_;
  Eigen::VectorXd ridges_;
  std::vector<Eigen::MatrixXd> chol_;  ///< L with Σ_c + ridge·I = L Lᵀ
  Eigen::VectorXd log_norm_;           ///< −½(D log 2π + log det Σ_c)
};

}  // namespace isense::har
