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
extern "C" void dsyevr_(const char* jobz, const char* range, const char* uplo, const int* n, double* a,
                        const int* lda, const double* vl, const double* vu, const int* il, const int* iu,
                        const double* abstol, int* m, double* w, double* z, const int* ldz, int* isuppz,
                        double* work, const int* lwork, int* iwork, const int* liwork, int* info);

/// The `k` largest eigenpairs of a symmetric matrix (lower triangle read), decreasing,
/// by LAPACK's MRRR (dsyevr with an index range): a fraction of the full decomposition's
/// cost when k ≪ d, which matters when PCA is refitted on every training fold.
void top_eigenpairs(Eigen::MatrixXd& cov, int k, Eigen::VectorXd& values, Eigen::MatrixXd& vectors) {
  const int n = static_cast<int>(cov.rows());
  const int il = n - k + 1, iu = n;
  const double zero = 0, abstol = 0;
  int m = 0, info = 0, lwork = -1, liwork = -1, iwork_query = 0;
  double work_query = 0;
  Eigen::VectorXd w(n);
  Eigen::MatrixXd z(n, k);
  std::vector<int> isuppz(static_cast<std::size_t>(2 * k));
  dsyevr_("V", "I", "L", &n, cov.data(), &n, &zero, &zero, &il, &iu, &abstol, &m, w.data(), z.data(), &n,
          isuppz.data(), &work_query, &lwork, &iwork_query, &liwork, &info);
  lwork = static_cast<int>(work_query);
  liwork = iwork_query;
  std::vector<double> work(static_cast<std::size_t>(lwork));
  std::vector<int> iwork(static_cast<std::size_t>(liwork));
  dsyevr_("V", "I", "L", &n, cov.data(), &n, &zero, &zero, &il, &iu, &abstol, &m, w.data(), z.data(), &n,
          isuppz.data(), work.data(), &lwork, iwork.data(), &liwork, &info);
  if (info != 0 || m != k) throw std::runtime_error("pca.fit: eigen-decomposition failed (dsyevr info " +
                                                    std::to_string(info) + ")");
  values.resize(k);
  vectors.resize(n, k);
  for (int j = 0; j < k; ++j) {  // LAPACK returns ascending order
    values[j] = w[k - 1 - j];
    vectors.col(j) = z.col(k - 1 - j);
  }
}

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
  Eigen::VectorXd var;
  Eigen::MatrixXd comp;
  top_eigenpairs(cov, dim, var, comp);
  var = var.cwiseMax(0.0);  // PSD: negative values are rounding noise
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
