#include "isense/har/discriminant.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <istream>
#include <limits>
#include <numbers>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "har/class_means.hpp"
#include "har/learn_common.hpp"
#include "har/gaussian_classes_io.hpp"
#include "har/model_io.hpp"
#include "isense/core/parallel.hpp"

namespace isense::har {
namespace {

constexpr int kModelVersion = 1;
/// Pivots below this many D·ε·trace are round-off, not variance (as Bdm).
constexpr double kPivotFloorFactor = 100.0;
constexpr double kFirstRidge = 1e-6;  ///< relative to trace/D; grows ×10
constexpr int kMaxRidgeSteps = 64;    ///< ×10 each: covers any finite scale
/// LDA's scatter is summed over at most kMaxChunks partials of ≥ kChunkRows rows; the
/// split depends on N only, so the thread count never changes the bits.
constexpr Eigen::Index kChunkRows = 1024;
constexpr Eigen::Index kMaxChunks = 8;
constexpr Eigen::Index kQueryBlock = 256;
/// Below this many rows, per-row triangular vector solves beat one blocked matrix solve.
constexpr Eigen::Index kSolveRows = 8;

struct Factor {
  Eigen::MatrixXd L;
  double ridge = 0.0;
};

/// L Lᵀ = cov + ridge·I (cov's lower triangle is read) with the smallest ridge of the
/// sequence 0, r0, 10·r0, ... whose factor is trusted; `fallback` is the scale when
/// trace(cov) = 0.
Factor regularised_cholesky(const Eigen::MatrixXd& cov, double fallback, const std::string& who) {
  const auto n = cov.rows();
  const double d = static_cast<double>(n);
  double scale = cov.trace() / d;
  if (!(scale > 0.0)) scale = fallback;
  const double floor = kPivotFloorFactor * d * std::numeric_limits<double>::epsilon() * d * scale;
  Eigen::MatrixXd a(n, n);
  double ridge = 0.0;
  for (int step = 0; step <= kMaxRidgeSteps; ++step) {
    a.triangularView<Eigen::Lower>() = cov;
    a.triangularView<Eigen::StrictlyUpper>().setZero();
    a.diagonal().array() += ridge;
    bool ok;
    {
      Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(a);  // in place: L in a
      ok = llt.info() == Eigen::Success;
    }
    if (ok) {
      const double min_pivot = a.diagonal().minCoeff();
      if (min_pivot * min_pivot >= floor) return {std::move(a), ridge};
    }
    ridge = ridge == 0.0 ? std::max(kFirstRidge * scale, floor) : 10.0 * ridge;
  }
  throw std::invalid_argument(who + ": covariance cannot be regularised");
}

/// Total variance of X per entry, or 1 if every training vector is equal.
double total_scale(const Eigen::MatrixXd& X) {
  const Eigen::RowVectorXd mean = X.colwise().mean();
  const double s = (X.rowwise() - mean).squaredNorm() / static_cast<double>(X.size());
  return s > 0.0 ? s : 1.0;
}

/// Scale for a zero-trace covariance: the pooled within-class variance, else the total.
double fallback_scale(const Eigen::MatrixXd& pooled_scatter, const Eigen::MatrixXd& X) {
  const double s = pooled_scatter.trace() / static_cast<double>(X.size());
  return s > 0.0 ? s : total_scale(X);
}

/// Σ ← (1 − g)Σ + g·(tr Σ/D)·I.
void shrink_to_identity(Eigen::MatrixXd& cov, double g) {
  if (g == 0.0) return;
  const double target = cov.trace() / static_cast<double>(cov.rows());
  cov *= 1.0 - g;
  cov.diagonal().array() += g * target;
}

/// Each row of s: present columns become log-softmax (floored), absent ones
/// kAbsentClassScore.
void to_log_posteriors(Eigen::MatrixXd& s, const Eigen::VectorXi& counts) {
  for (Eigen::Index r = 0; r < s.rows(); ++r) {
    double top = detail::kLowestPresentScore;
    for (Eigen::Index c = 0; c < s.cols(); ++c)
      if (counts[c] > 0) top = std::max(top, s(r, c));
    double sum = 0.0;
    for (Eigen::Index c = 0; c < s.cols(); ++c)
      if (counts[c] > 0) sum += std::exp(s(r, c) - top);
    const double log_z = top + std::log(sum);
    for (Eigen::Index c = 0; c < s.cols(); ++c)
      s(r, c) = counts[c] > 0 ? std::max(s(r, c) - log_z, detail::kLowestPresentScore)
                              : detail::kAbsentClassScore;
  }
}

std::vector<int> present_classes(const Eigen::VectorXi& counts) {
  std::vector<int> p;
  for (Eigen::Index c = 0; c < counts.size(); ++c)
    if (counts[c] > 0) p.push_back(static_cast<int>(c));
  return p;
}

/// Rows of X per label.
std::vector<std::vector<Eigen::Index>> rows_per_class(const Eigen::VectorXi& y, int num_classes) {
  std::vector<std::vector<Eigen::Index>> rows(static_cast<std::size_t>(num_classes));
  for (Eigen::Index i = 0; i < y.size(); ++i) rows[static_cast<std::size_t>(y[i])].push_back(i);
  return rows;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Lda

Lda::Lda(const ClassifierOptions& options) : options_(options) { options_.Validate(); }

void Lda::fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) {
  detail::check_training_set(X, y, num_classes, "lda");
  detail::ClassMeans m = detail::class_means(X, y, num_classes);
  const Eigen::Index n = X.rows(), d = X.cols();

  // Pooled within-class scatter S (lower triangle) over fixed row chunks.
  const Eigen::Index chunk = std::max(kChunkRows, (n + kMaxChunks - 1) / kMaxChunks);
  const auto chunks = static_cast<std::size_t>((n + chunk - 1) / chunk);
  std::vector<Eigen::MatrixXd> partial(chunks);
  core::parallel_for(chunks, [&](std::size_t k) {
    const Eigen::Index begin = static_cast<Eigen::Index>(k) * chunk;
    const Eigen::Index rows = std::min(n, begin + chunk) - begin;
    Eigen::MatrixXd centred = X.middleRows(begin, rows);
    for (Eigen::Index i = 0; i < rows; ++i) centred.row(i) -= m.means.row(y[begin + i]);
    partial[k] = Eigen::MatrixXd::Zero(d, d);
    partial[k].selfadjointView<Eigen::Lower>().rankUpdate(centred.transpose());
  }, options_.threads);
  Eigen::MatrixXd cov = std::move(partial[0]);
  for (std::size_t k = 1; k < chunks; ++k) cov += partial[k];
  partial.clear();

  const double fallback = fallback_scale(cov, X);
  cov /= static_cast<double>(n);  // ML estimate, = Rqda's Σ_k(λ = 1)
  shrink_to_identity(cov, options_.lda_shrinkage);
  Factor f = regularised_cholesky(cov, fallback, "lda");
  cov.resize(0, 0);

  center_ = X.colwise().mean();
  // W = Σ⁻¹ (μ_k − m)ᵀ by two triangular solves.
  Eigen::MatrixXd w = (m.means.rowwise() - center_).transpose();
  f.L.triangularView<Eigen::Lower>().solveInPlace(w);
  f.L.transpose().triangularView<Eigen::Upper>().solveInPlace(w);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(num_classes);
  for (int c = 0; c < num_classes; ++c) {
    if (m.counts[c] == 0) {
      w.col(c).setZero();
      continue;
    }
    const double prior = static_cast<double>(m.counts[c]) / static_cast<double>(n);
    b[c] = -0.5 * (m.means.row(c) - center_).dot(w.col(c)) + std::log(prior);
  }
  counts_ = std::move(m.counts);
  weights_ = std::move(w);
  biases_ = std::move(b);
  ridge_ = f.ridge;
}

Eigen::MatrixXd Lda::discriminants_unchecked(const Eigen::MatrixXd& X) const {
  Eigen::MatrixXd s(X.rows(), num_classes());
  detail::for_row_blocks(X.rows(), options_.threads, [&](Eigen::Index begin, Eigen::Index end) {
    const Eigen::MatrixXd centred = X.middleRows(begin, end - begin).rowwise() - center_;
    Eigen::MatrixXd block = centred * weights_;
    block.rowwise() += biases_.transpose();
    for (Eigen::Index c = 0; c < block.cols(); ++c)
      for (Eigen::Index r = 0; r < block.rows(); ++r)
        s(begin + r, c) = counts_[c] > 0 ? std::max(block(r, c), detail::kLowestPresentScore)
                                         : detail::kAbsentClassScore;
  }, kQueryBlock);
  return s;
}

Eigen::MatrixXd Lda::discriminants(const Eigen::MatrixXd& X) const {
  detail::check_query(X, num_features(), "lda");
  return discriminants_unchecked(X);
}

Eigen::MatrixXd Lda::scores(const Eigen::MatrixXd& X) const {
  detail::check_query(X, num_features(), "lda");
  Eigen::MatrixXd s = discriminants_unchecked(X);
  to_log_posteriors(s, counts_);
  return s;
}

void Lda::save(std::ostream& out) const {
  detail::ModelWriter w(out, "lda", kModelVersion);
  w.count("classes", num_classes());
  w.count("features", num_features());
  w.ints("counts", counts_);
  w.matrix("center", center_);
  w.matrix("weights", weights_);
  w.matrix("biases", biases_);
  w.matrix("ridge", Eigen::MatrixXd::Constant(1, 1, ridge_));
  w.finish();
}

void Lda::load(std::istream& in) {
  detail::ModelReader r(in, "lda", kModelVersion);
  const auto c = r.count("classes", 1, std::numeric_limits<int>::max());
  const auto d = r.count("features", 1, std::numeric_limits<int>::max());
  Eigen::VectorXi counts = r.ints("counts", c, 0, std::numeric_limits<int>::max());
  const Eigen::MatrixXd center = r.matrix("center", 1, d);
  Eigen::MatrixXd weights = r.matrix("weights", d, c);
  const Eigen::MatrixXd biases = r.matrix("biases", c, 1);
  const Eigen::MatrixXd ridge = r.matrix("ridge", 1, 1);
  r.finish();
  if ((counts.array() == 0).all()) r.fail("no class has training samples");
  if (!center.allFinite() || !weights.allFinite() || !biases.allFinite() || !ridge.allFinite())
    r.fail("non-finite parameter");
  if (ridge(0, 0) < 0.0) r.fail("negative ridge");
  counts_ = std::move(counts);
  center_ = center.row(0);
  weights_ = std::move(weights);
  biases_ = biases.col(0);
  ridge_ = ridge(0, 0);
}

std::unique_ptr<Classifier> Lda::clone_unfitted() const { return std::make_unique<Lda>(options_); }

// ---------------------------------------------------------------------------------------
// Rqda

Rqda::Rqda(const ClassifierOptions& options) : options_(options) { options_.Validate(); }

void Rqda::fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) {
  detail::check_training_set(X, y, num_classes, "rqda");
  detail::ClassMeans m = detail::class_means(X, y, num_classes);
  const Eigen::Index d = X.cols();
  const double n = static_cast<double>(X.rows());
  const auto rows = rows_per_class(y, num_classes);
  const std::vector<int> present = present_classes(m.counts);

  // Class scatters S_k (lower triangles), one task per class; they become the factors.
  std::vector<Eigen::MatrixXd> chol(static_cast<std::size_t>(num_classes));
  core::parallel_for(present.size(), [&](std::size_t i) {
    const auto c = static_cast<std::size_t>(present[i]);
    const Eigen::MatrixXd centred = X(rows[c], Eigen::all).rowwise() - m.means.row(present[i]);
    chol[c] = Eigen::MatrixXd::Zero(d, d);
    chol[c].selfadjointView<Eigen::Lower>().rankUpdate(centred.transpose());
  }, options_.threads);
  Eigen::MatrixXd pooled = Eigen::MatrixXd::Zero(d, d);  // S, summed in class order
  for (int c : present) pooled += chol[static_cast<std::size_t>(c)];
  const double fallback = fallback_scale(pooled, X);

  const double lambda = options_.rqda_lambda, gamma = options_.rqda_gamma;
  Eigen::VectorXd ridges = Eigen::VectorXd::Zero(num_classes);
  core::parallel_for(present.size(), [&](std::size_t i) {
    const int c = present[i];
    Eigen::MatrixXd& cov = chol[static_cast<std::size_t>(c)];
    const double weight = (1.0 - lambda) * m.counts[c] + lambda * n;  // > 0: N_k ≥ 1
    cov = ((1.0 - lambda) * cov + lambda * pooled) / weight;
    shrink_to_identity(cov, gamma);
    Factor f = regularised_cholesky(cov, fallback, "rqda");
    cov = std::move(f.L);
    ridges[c] = f.ridge;
  }, options_.threads);

  means_ = std::move(m.means);
  counts_ = std::move(m.counts);
  ridges_ = std::move(ridges);
  chol_ = std::move(chol);
  finish_model();
}

void Rqda::finish_model() {
  const double d = static_cast<double>(num_features());
  log_norm_ = Eigen::VectorXd::Constant(num_classes(), detail::kAbsentClassScore);
  for (int c = 0; c < num_classes(); ++c)
    if (counts_[c] > 0)
      log_norm_[c] = -0.5 * d * std::log(2.0 * std::numbers::pi) -
                     cholesky(c).diagonal().array().log().sum();
}

Eigen::MatrixXd Rqda::log_likelihoods_unchecked(const Eigen::MatrixXd& X) const {
  const Eigen::Index n = X.rows();
  Eigen::MatrixXd s = Eigen::MatrixXd::Constant(n, num_classes(), detail::kAbsentClassScore);
  const std::vector<int> present = present_classes(counts_);
  if (n == 0) return s;
  // One task per (row block, class): a single query row still uses every worker.
  const Eigen::Index blocks = (n + kQueryBlock - 1) / kQueryBlock;
  const auto tasks = static_cast<std::size_t>(blocks) * present.size();
  core::parallel_for(tasks, [&](std::size_t t) {
    const Eigen::Index begin = static_cast<Eigen::Index>(t / present.size()) * kQueryBlock;
    const Eigen::Index len = std::min(n, begin + kQueryBlock) - begin;
    const int c = present[t % present.size()];
    // z = L⁻¹(x − μ): (x − μ)ᵀ Σ⁻¹ (x − μ) = |z|².
    auto put = [&](Eigen::Index i, double sq) {
      s(begin + i, c) = std::max(log_norm_[c] - 0.5 * sq, detail::kLowestPresentScore);
    };
    if (len < kSolveRows) {  // Eigen's vector solve is ~2× faster than a 1-row matrix solve
      for (Eigen::Index i = 0; i < len; ++i) {
        Eigen::VectorXd z = (X.row(begin + i) - means_.row(c)).transpose();
        cholesky(c).triangularView<Eigen::Lower>().solveInPlace(z);
        put(i, z.squaredNorm());
      }
      return;
    }
    Eigen::MatrixXd z = X.middleRows(begin, len).rowwise() - means_.row(c);
    cholesky(c).transpose().triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(z);
    for (Eigen::Index i = 0; i < len; ++i) put(i, z.row(i).squaredNorm());
  }, options_.threads);
  return s;
}

Eigen::MatrixXd Rqda::log_likelihoods(const Eigen::MatrixXd& X) const {
  detail::check_query(X, num_features(), "rqda");
  return log_likelihoods_unchecked(X);
}

Eigen::MatrixXd Rqda::scores(const Eigen::MatrixXd& X) const {
  detail::check_query(X, num_features(), "rqda");
  Eigen::MatrixXd s = log_likelihoods_unchecked(X);
  const double total = static_cast<double>(counts_.sum());
  for (int c = 0; c < num_classes(); ++c)
    if (counts_[c] > 0) s.col(c).array() += std::log(static_cast<double>(counts_[c]) / total);
  to_log_posteriors(s, counts_);
  return s;
}

void Rqda::save(std::ostream& out) const {
  detail::save_gaussian_classes(out, "rqda", kModelVersion, counts_, means_, ridges_, chol_);
}

void Rqda::load(std::istream& in) {
  detail::GaussianClasses g = detail::load_gaussian_classes(in, "rqda", kModelVersion);
  means_ = std::move(g.means);
  counts_ = std::move(g.counts);
  ridges_ = std::move(g.ridges);
  chol_ = std::move(g.chol);
  finish_model();
}

std::unique_ptr<Classifier> Rqda::clone_unfitted() const {
  return std::make_unique<Rqda>(options_);
}

}  // namespace isense::har
