#pragma once
/// Gaussian discriminant analysis beyond the thesis: linear discriminant analysis (LDA,
/// one shrunk pooled covariance) and Friedman's (1989) regularized discriminant analysis
/// (RDA, a regularized QDA). Both score log posteriors.
#include <Eigen/Core>
#include <vector>

#include "isense/har/classifier.hpp"

namespace isense::har {

/// Every class is N(μ_k, Σ) with one pooled within-class covariance; priors π_k = N_k/N.
///   Σ = S/N, S = Σ_k Σ_{i∈k} (x_i − μ_k)(x_i − μ_k)ᵀ        (ML estimate, as Rqda's λ = 1)
///   Σ ← (1 − s)Σ + s·(tr Σ/D)·I,  s = options.lda_shrinkage
/// Discriminant (textbook δ_k(x) = xᵀΣ⁻¹μ_k − ½μ_kᵀΣ⁻¹μ_k + log π_k, shifted by the
/// class-independent xᵀΣ⁻¹m − ½mᵀΣ⁻¹m so that x far from the origin loses no digits):
///   δ_k(x) = (x − m)ᵀ W_k + b_k,  W_k = Σ⁻¹(μ_k − m),  b_k = −½(μ_k − m)ᵀW_k + log π_k
/// with m the training mean. scores() = δ_k − logsumexp_j δ_j = log P(k | x): each row's
/// exponentials sum to 1 over the present classes.
///
/// - Σ is factored by Cholesky (LLT). If that fails or a pivot L_ii² is below
///   100·D·ε·tr Σ (round-off), ridge = max(10⁻⁶·tr Σ/D, that floor) is added to the
///   diagonal, ×10 until accepted; tr Σ = 0 (all classes single points or constant) uses
///   the training set's total variance (or 1) as the scale.
/// - A class without training samples scores numeric_limits<double>::lowest() (log 0 kept
///   finite, as every classifier here) and is never predicted; present classes' log
///   posteriors are floored at lowest()/2.
/// - fit() and scores() use options.threads workers; results do not depend on it.
class Lda final : public Classifier {
 public:
  explicit Lda(const ClassifierOptions& options = {});
  std::string name() const override { return "lda"; }
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) override;
  /// N × num_classes log posteriors log P(k | x).
  Eigen::MatrixXd scores(const Eigen::MatrixXd& X) const override;
  void save(std::ostream& out) const override;
  void load(std::istream& in) override;
  std::unique_ptr<Classifier> clone_unfitted() const override;
  int num_classes() const override { return static_cast<int>(counts_.size()); }
  int num_features() const override { return static_cast<int>(weights_.rows()); }

  /// N × num_classes unnormalised discriminants δ_k(x) (absent classes lowest()).
  Eigen::MatrixXd discriminants(const Eigen::MatrixXd& X) const;
  /// Training samples per class.
  const Eigen::VectorXi& counts() const { return counts_; }
  /// 1 × D training mean m.
  const Eigen::RowVectorXd& center() const { return center_; }
  /// D × num_classes weights W (zero columns for absent classes).
  const Eigen::MatrixXd& weights() const { return weights_; }
  /// num_classes biases b (0 for absent classes).
  const Eigen::VectorXd& biases() const { return biases_; }
  /// Ridge added to the shrunk covariance's diagonal (0 = none needed).
  double ridge() const { return ridge_; }

 private:
  Eigen::MatrixXd discriminants_unchecked(const Eigen::MatrixXd& X) const;
  ClassifierOptions options_;
  Eigen::VectorXi counts_;
  Eigen::RowVectorXd center_;
  Eigen::MatrixXd weights_;  ///< D × K
  Eigen::VectorXd biases_;
  double ridge_ = 0.0;
};

/// Regularized discriminant analysis (Friedman 1989): class k is N(μ_k, Σ_k(λ, γ)) with
///   Σ_k(λ)    = ((1 − λ) S_k + λ S) / ((1 − λ) N_k + λ N)
///   Σ_k(λ, γ) = (1 − γ) Σ_k(λ) + γ (tr Σ_k(λ)/D) I
/// where S_k is class k's scatter about μ_k, S = Σ_k S_k, λ = options.rqda_lambda,
/// γ = options.rqda_gamma; priors π_k = N_k/N. λ = 0, γ = 0 is ML QDA (Bdm's model with
/// priors); λ = 1, γ = 0 is Lda with lda_shrinkage = 0.
///   δ_k(x) = log π_k − ½ log|Σ_k| − ½ (x − μ_k)ᵀ Σ_k⁻¹ (x − μ_k)
/// scores() = δ_k − logsumexp_j δ_j = log P(k | x).
///
/// - Each Σ_k is factored L_k L_kᵀ with Lda's ridge rule (zero trace: the pooled
///   within-class trace/D, else the total variance, else 1, as scale); scores() solves
///   (x − μ_k)ᵀ L_k⁻ᵀ for blocks of rows (a triangular solve with many right-hand sides:
///   ~D² flops per row and class; D = 1,170, K = 19: ~1.4 ms per row on one core, while a
///   lone row costs ~4–8 ms because all K factors are streamed from memory for it).
/// - Memory: K dense D × D factors (19 × 1,170² doubles ≈ 210 MB); save() writes them
///   packed (D(D+1)/2 per class) as text (≈ 290 MB for that size).
/// - Absent classes, floors and threads as Lda.
class Rqda final : public Classifier {
 public:
  explicit Rqda(const ClassifierOptions& options = {});
  std::string name() const override { return "rqda"; }
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) override;
  /// N × num_classes log posteriors log P(k | x).
  Eigen::MatrixXd scores(const Eigen::MatrixXd& X) const override;
  void save(std::ostream& out) const override;
  void load(std::istream& in) override;
  std::unique_ptr<Classifier> clone_unfitted() const override;
  int num_classes() const override { return static_cast<int>(means_.rows()); }
  int num_features() const override { return static_cast<int>(means_.cols()); }

  /// N × num_classes log N(x; μ_k, Σ_k(λ, γ)) (with the −D/2·log 2π; absent classes
  /// lowest(), present ones floored at lowest()/2).
  Eigen::MatrixXd log_likelihoods(const Eigen::MatrixXd& X) const;
  /// num_classes × D class means (zero rows for absent classes).
  const Eigen::MatrixXd& means() const { return means_; }
  /// Training samples per class.
  const Eigen::VectorXi& counts() const { return counts_; }
  /// Ridge added to each class's regularized covariance (0 = none needed).
  const Eigen::VectorXd& ridges() const { return ridges_; }
  /// Lower Cholesky factor of class c's covariance (plus ridge); empty for absent classes.
  const Eigen::MatrixXd& cholesky(int c) const { return chol_[static_cast<std::size_t>(c)]; }

 private:
  void finish_model();
  Eigen::MatrixXd log_likelihoods_unchecked(const Eigen::MatrixXd& X) const;
  ClassifierOptions options_;
  Eigen::MatrixXd means_;
  Eigen::VectorXi counts_;
  Eigen::VectorXd ridges_;
  std::vector<Eigen::MatrixXd> chol_;  ///< L_k with Σ_k + ridge_k·I = L_k L_kᵀ
  Eigen::VectorXd log_norm_;           ///< −½(D log 2π + log|Σ_k|)
};

}  // namespace isense::har
