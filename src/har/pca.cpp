#include "isense/har/pca.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <istream>
#include <numeric>
#include <ostream>
#include <stdexcept>
#include <string>

#include "har/model_io.hpp"

namespace isense::har {
namespace {
constexpr int kFormatVersion = 1;

/// Makes each column's entry of largest magnitude positive (first such entry on ties), so
/// the components do not depend on the eigensolver's arbitrary signs.
void fix_signs(Eigen::MatrixXd& v) {
  for (Eigen::Index j = 0; j < v.cols(); ++j) {
    Eigen::Index arg = 0;
    v.col(j).cwiseAbs().maxCoeff(&arg);
    if (v(arg, j) < 0) v.col(j) = -v.col(j);
  }
}
}  // namespace

void Pca::fit(const Eigen::MatrixXd& X, int dim) {
  const Eigen::Index n = X.rows(), d = X.cols();
  if (d < 1) throw std::invalid_argument("pca.fit: X has no columns");
  if (dim < 1 || dim > d)
    throw std::invalid_argument("pca.fit: dim = " + std::to_string(dim) + " outside [1, " +
                                std::to_string(d) + "]");
  if (n < 2) throw std::invalid_argument("pca.fit: need at least 2 rows, got " + std::to_string(n));
  if (!X.allFinite()) throw std::invalid_argument("pca.fit: X has non-finite entries");

  const Eigen::RowVectorXd mu = X.colwise().mean();
  const Eigen::MatrixXd xc = X.rowwise() - mu;
  // Sample covariance (N − 1 normalization, as MATLAB's cov/princomp); lower triangle only.
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(d, d);
  cov.selfadjointView<Eigen::Lower>().rankUpdate(xc.transpose(), 1.0 / static_cast<double>(n - 1));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(cov);  // reads the lower triangle
  if (es.info() != Eigen::Success) throw std::runtime_error("pca.fit: eigen-decomposition failed");

  // Eigen returns increasing eigenvalues; take them in decreasing order (stable on ties).
  std::vector<Eigen::Index> order(static_cast<std::size_t>(d));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  const Eigen::VectorXd& ev = es.eigenvalues();
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return ev[a] > ev[b]; });
  Eigen::MatrixXd comp(d, dim);
  Eigen::VectorXd var(dim);
  for (int k = 0; k < dim; ++k) {
    const Eigen::Index j = order[static_cast<std::size_t>(k)];
    comp.col(k) = es.eigenvectors().col(j);
    var[k] = std::max(0.0, ev[j]);  // PSD: negative values are rounding noise
  }
  fix_signs(comp);
  mean = mu;
  components = std::move(comp);
  explained_variance = std::move(var);
}

Eigen::MatrixXd Pca::transform(const Eigen::MatrixXd& X) const {
  if (components.size() == 0) throw std::logic_error("pca.transform: not fitted");
  if (X.cols() != mean.size())
    throw std::invalid_argument("pca.transform: X has " + std::to_string(X.cols()) +
                                " columns, the PCA " + std::to_string(mean.size()));
  return (X.rowwise() - mean) * components;
}

void Pca::save(std::ostream& out) const {
  if (components.size() == 0) throw std::logic_error("pca.save: not fitted");
  detail::ModelWriter w(out, "pca", kFormatVersion);
  w.count("dimension", components.rows());
  w.count("components", components.cols());
  w.matrix("mean", mean);
  w.matrix("variance", explained_variance.transpose());
  w.matrix("components", components);
  w.finish();
}

void Pca::load(std::istream& in) {
  detail::ModelReader r(in, "pca", kFormatVersion);
  const auto d = static_cast<Eigen::Index>(r.count("dimension", 1, 1 << 20));
  const auto k = static_cast<Eigen::Index>(r.count("components", 1, d));
  Eigen::RowVectorXd mu = r.matrix("mean", 1, d);
  Eigen::VectorXd var = r.matrix("variance", 1, k).transpose();
  Eigen::MatrixXd comp = r.matrix("components", d, k);
  r.finish();
  if (!mu.allFinite() || !var.allFinite() || !comp.allFinite()) r.fail("non-finite entry");
  mean = std::move(mu);
  explained_variance = std::move(var);
  components = std::move(comp);
}

}  // namespace isense::har
