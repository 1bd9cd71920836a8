// Accuracy on 19 Gaussian blobs against error bounds derived from the fitted models.
//
// Data: class k ~ N(μ_k, σ²I) in 30-D with μ_k = (Δ/√2)·e_k, so every pair of true means
// is Δ apart (Bayes error ≤ 18·Q(Δ/2σ) ≈ 0.42% for Δ = 7σ). For a fitted model, the
// probability p_k that a fresh class-k vector is misclassified is bounded by a union over
// the 18 rivals j of P_k(rival j scores at least as high):
//   LSM: the event is a half-space, P = Q(m_kj/σ) exactly, with m_kj the signed distance
//        from μ_k to the bisector of the fitted means m̂_k, m̂_j;
//   BDM: g_j − g_k is a quadratic form f(x) = xᵀAx + bᵀx + c of a Gaussian, and
//        P(f ≥ 0) ≤ min_s E[e^{s f}] (Chernoff) has a closed form.
// The test errors are independent Bernoulli(p_k) draws, so by Bernstein's inequality the
// count exceeds μ = Σ_k n_k·min(1, p̄_k) by more than a = L/3 + √(L²/9 + 2μL) with
// probability ≤ e^{−L}; L = ln 10⁹. The asserted bound is μ + a: no tuned factor.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "isense/har/bdm.hpp"
#include "isense/har/lsm.hpp"
#include "models_synthetic.hpp"

namespace isense::har {
namespace {

constexpr int kClasses = 19, kDim = 30, kTrainPerClass = 600, kTestPerClass = 100;
constexpr double kSigma = 1.0, kSeparation = 7.0;
const double kLogInvDelta = std::log(1e9);
/// Errors of guessing: a bound above this would say nothing.
constexpr double kChanceErrors = kClasses * kTestPerClass * (1.0 - 1.0 / kClasses);

struct Blobs {
  Eigen::MatrixXd means = Eigen::MatrixXd::Zero(kClasses, kDim);
  testing::LabelledSet train, test;
  Blobs() {
    for (int k = 0; k < kClasses; ++k) means(k, k) = kSeparation / std::numbers::sqrt2;
    train = testing::isotropic_blobs(means, kTrainPerClass, kSigma, 101);
    test = testing::isotropic_blobs(means, kTestPerClass, kSigma, 202);
  }
};

double gaussian_tail(double z) { return 0.5 * std::erfc(z / std::numbers::sqrt2); }

/// Largest error count compatible with per-class error bounds p (Bernstein, e^{−L}).
double error_count_bound(const Eigen::VectorXd& p, int per_class) {
  const double mu = per_class * p.cwiseMin(1.0).sum();
  const double L = kLogInvDelta;
  return mu + L / 3.0 + std::sqrt(L * L / 9.0 + 2.0 * mu * L);
}

int errors(const Classifier& c, const testing::LabelledSet& s) {
  return static_cast<int>((c.predict(s.X).array() != s.y.array()).count());
}

TEST(Accuracy, LsmWithinItsDerivedBound) {
  const Blobs b;
  Lsm lsm;
  lsm.fit(b.train.X, b.train.y, kClasses);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(kClasses);
  for (int k = 0; k < kClasses; ++k)
    for (int j = 0; j < kClasses; ++j) {
      if (j == k) continue;
      const Eigen::RowVectorXd mk = lsm.means().row(k), mj = lsm.means().row(j);
      const Eigen::RowVectorXd normal = (mk - mj) / (mk - mj).norm();
      const double margin = normal.dot(b.means.row(k) - 0.5 * (mk + mj));
      p[k] += gaussian_tail(margin / kSigma);
    }
  const double bound = error_count_bound(p, kTestPerClass);
  const int e = errors(lsm, b.test);
  EXPECT_LE(e, bound);
  EXPECT_LT(bound, kChanceErrors);  // the bound says something
  ::testing::Test::RecordProperty("lsm_errors", e);
  ::testing::Test::RecordProperty("lsm_error_bound", static_cast<int>(bound));
}

/// log E[exp(xᵀAx + bᵀx + c)] for x ~ N(μ, σ²I), or +∞ where it diverges.
double log_mgf(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double c,
               const Eigen::VectorXd& mu, double sigma) {
  const Eigen::Index d = A.rows();
  const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(d, d) / (sigma * sigma) - 2.0 * A;
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  const Eigen::VectorXd h = 2.0 * A * mu + b;
  const double log_det_m = 2.0 * Eigen::MatrixXd(llt.matrixL()).diagonal().array().log().sum();
  // det(I − 2σ²A) = σ^{2d} det M
  return c + mu.dot(A * mu) + b.dot(mu) - 0.5 * (2.0 * d * std::log(sigma) + log_det_m) +
         0.5 * h.dot(llt.solve(h));
}

TEST(Accuracy, BdmWithinItsDerivedChernoffBound) {
  const Blobs b;
  Bdm bdm;
  bdm.fit(b.train.X, b.train.y, kClasses);
  std::vector<Eigen::MatrixXd> P(kClasses);
  std::vector<double> log_det_p(kClasses);
  for (int k = 0; k < kClasses; ++k) {
    const Eigen::MatrixXd Linv = bdm.cholesky(k).triangularView<Eigen::Lower>().solve(
        Eigen::MatrixXd::Identity(kDim, kDim));
    P[std::size_t(k)] = Linv.transpose() * Linv;
    log_det_p[std::size_t(k)] = -2.0 * bdm.cholesky(k).diagonal().array().log().sum();
  }
  Eigen::VectorXd p = Eigen::VectorXd::Zero(kClasses);
  for (int k = 0; k < kClasses; ++k) {
    const auto& Pk = P[std::size_t(k)];
    const Eigen::VectorXd mk = bdm.means().row(k).transpose(), mu = b.means.row(k).transpose();
    for (int j = 0; j < kClasses; ++j) {
      if (j == k) continue;
      const auto& Pj = P[std::size_t(j)];
      const Eigen::VectorXd mj = bdm.means().row(j).transpose();
      // f = g_j − g_k = xᵀAx + bᵀx + c
      const Eigen::MatrixXd A = 0.5 * (Pk - Pj);
      const Eigen::VectorXd lin = Pj * mj - Pk * mk;
      const double c = -0.5 * mj.dot(Pj * mj) + 0.5 * mk.dot(Pk * mk) +
                       0.5 * (log_det_p[std::size_t(j)] - log_det_p[std::size_t(k)]);
      double best = 0.0;  // log 1
      for (double s = 0.05; s < 1.0; s += 0.05)
        best = std::min(best, log_mgf(s * A, s * lin, s * c, mu, kSigma));
      p[k] += std::exp(best);
    }
  }
  const double bound = error_count_bound(p, kTestPerClass);
  const int e = errors(bdm, b.test);
  EXPECT_LE(e, bound);
  EXPECT_LT(bound, kChanceErrors);
  ::testing::Test::RecordProperty("bdm_errors", e);
  ::testing::Test::RecordProperty("bdm_error_bound", static_cast<int>(bound));
}

}  // namespace
}  // namespace isense::har
