#include "isense/har/bdm.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <istream>
#include <limits>
#include <numbers>
#include <ostream>
#include <stdexcept>

#include "har/class_means.hpp"
#include "har/learn_common.hpp"
#include "har/gaussian_classes_io.hpp"
#include "har/model_io.hpp"

namespace isense::har {
namespace {

constexpr int kModelVersion = 1;
/// Pivots below this many D·ε·trace are round-off, not variance (Cholesky backward error).
constexpr double kPivotFloorFactor = 100.0;
constexpr int kMaxRidgeSteps = 64;  ///< ×10 each: covers any finite scale

struct Factor {
  Eigen::MatrixXd L;
  double ridge = 0.0;
};

/// L Lᵀ = cov + ridge·I with the smallest ridge of the sequence 0, r0, 10·r0, ... whose
/// factor is trusted (see Bdm's class comment).
Factor regularised_cholesky(const Eigen::MatrixXd& cov, double ridge_rel, double fallback) {
  const double d = static_cast<double>(cov.rows());
  double scale = cov.trace() / d;
  if (!(scale > 0.0)) scale = fallback;
  const double floor = kPivotFloorFactor * d * std::numeric_limits<double>::epsilon() * d * scale;
  double ridge = 0.0;
  for (int step = 0; step <= kMaxRidgeSteps; ++step) {
    Eigen::MatrixXd a = cov;
    a.diagonal().array() += ridge;
    Eigen::LLT<Eigen::MatrixXd> llt(a);
    if (llt.info() == Eigen::Success) {
      Eigen::MatrixXd L = llt.matrixL();
      const double min_pivot = L.diagonal().minCoeff();
      if (min_pivot * min_pivot >= floor) return {std::move(L), ridge};
    }
    ridge = ridge == 0.0 ? std::max(ridge_rel * scale, floor) : 10.0 * ridge;
  }
  throw std::invalid_argument("bdm: covariance cannot be regularised (non-finite input?)");
}

/// trace of the pooled training scatter / D, or 1 if every training vector is equal.
double pooled_scale(const Eigen::MatrixXd& X) {
  const Eigen::RowVectorXd mean = X.colwise().mean();
  const double s = (X.rowwise() - mean).squaredNorm() / static_cast<double>(X.size());
  return s > 0.0 ? s : 1.0;
}

}  // namespace

Bdm::Bdm(const ClassifierOptions& options) : options_(options) { options_.Validate(); }

void Bdm::fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) {
  detail::check_training_set(X, y, num_classes, "bdm");
  detail::ClassMeans m = detail::class_means(X, y, num_classes);
  const Eigen::Index d = X.cols();
  std::vector<std::vector<Eigen::Index>> rows(static_cast<std::size_t>(num_classes));
  for (Eigen::Index i = 0; i < X.rows(); ++i) rows[static_cast<std::size_t>(y[i])].push_back(i);
  double fallback = -1.0;  // computed only if a class has zero scatter
  ridges_ = Eigen::VectorXd::Zero(num_classes);
  chol_.assign(static_cast<std::size_t>(num_classes), Eigen::MatrixXd());
  for (int c = 0; c < num_classes; ++c) {
    const auto& idx = rows[static_cast<std::size_t>(c)];
    if (idx.empty()) continue;
    const Eigen::MatrixXd centered = X(idx, Eigen::all).rowwise() - m.means.row(c);
    Eigen::MatrixXd cov(d, d);
    cov.noalias() = centered.transpose() * centered;
    cov /= static_cast<double>(idx.size());  // ML estimate (1/N_c)
    if (!(cov.trace() > 0.0) && fallback < 0.0) fallback = pooled_scale(X);
    Factor f = regularised_cholesky(cov, options_.bdm_ridge, fallback);
    chol_[static_cast<std::size_t>(c)] = std::move(f.L);
    ridges_[c] = f.ridge;
  }
  means_ = std::move(m.means);
  counts_ = std::move(m.counts);
  finish_model();
}

void Bdm::finish_model() {
  const double d = static_cast<double>(num_features());
  log_norm_ = Eigen::VectorXd::Constant(num_classes(), detail::kAbsentClassScore);
  for (int c = 0; c < num_classes(); ++c)
    if (counts_[c] > 0)
      log_norm_[c] = -0.5 * d * std::log(2.0 * std::numbers::pi) -
                     cholesky(c).diagonal().array().log().sum();
}

Eigen::MatrixXd Bdm::scores(const Eigen::MatrixXd& X) const {
  detail::check_query(X, num_features(), "bdm");
  Eigen::MatrixXd s(X.rows(), num_classes());
  detail::for_row_blocks(X.rows(), options_.threads, [&](Eigen::Index begin, Eigen::Index end) {
    for (int c = 0; c < num_classes(); ++c) {
      if (counts_[c] == 0) {
        s.col(c).segment(begin, end - begin).setConstant(detail::kAbsentClassScore);
        continue;
      }
      // z = L⁻¹(x − μ), so (x − μ)ᵀ Σ⁻¹ (x − μ) = |z|².
      Eigen::MatrixXd z = (X.middleRows(begin, end - begin).rowwise() - means_.row(c)).transpose();
      cholesky(c).triangularView<Eigen::Lower>().solveInPlace(z);
      for (Eigen::Index i = 0; i < z.cols(); ++i)
        s(begin + i, c) =
            std::max(log_norm_[c] - 0.5 * z.col(i).squaredNorm(), detail::kLowestPresentScore);
    }
  }, 256);
  return s;
}

void Bdm::save(std::ostream& out) const {
  detail::save_gaussian_classes(out, "bdm", kModelVersion, counts_, means_, ridges_, chol_);
}

void Bdm::load(std::istream& in) {
  detail::GaussianClasses g = detail::load_gaussian_classes(in, "bdm", kModelVersion);
  means_ = std::move(g.means);
  counts_ = std::move(g.counts);
  ridges_ = std::move(g.ridges);
  chol_ = std::move(g.chol);
  finish_model();
}

std::unique_ptr<Classifier> Bdm::clone_unfitted() const { return std::make_unique<Bdm>(options_); }

}  // namespace isense::har
