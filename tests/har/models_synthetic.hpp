#pragma once
/// Synthetic labelled sets for the classifier tests and benchmarks (header-only, portable:
/// mt19937_64 plus our own Box–Muller, so every platform draws the same numbers).
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

namespace isense::har::testing {

class Normal {
 public:
  explicit Normal(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double operator()() {
    const double u = 1.0 - uniform(), v = uniform();  // u in (0, 1]
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
  }

 private:
  std::mt19937_64 engine_;
};

struct LabelledSet {
  Eigen::MatrixXd X;
  Eigen::VectorXi y;
};

/// `per_class` vectors per class, class k drawn from N(means.row(k), sigma² I); rows are
/// ordered class by class.
inline LabelledSet isotropic_blobs(const Eigen::MatrixXd& means, int per_class, double sigma,
                                   std::uint64_t seed) {
  Normal normal(seed);
  const auto c = means.rows(), d = means.cols();
  LabelledSet s{Eigen::MatrixXd(c * per_class, d), Eigen::VectorXi(c * per_class)};
  for (Eigen::Index k = 0; k < c; ++k)
    for (int i = 0; i < per_class; ++i) {
      const Eigen::Index r = k * per_class + i;
      for (Eigen::Index f = 0; f < d; ++f) s.X(r, f) = means(k, f) + sigma * normal();
      s.y[r] = static_cast<int>(k);
    }
  return s;
}

/// Stand-in for the thesis's 30 PCA features scaled to [0, 1] (Sec. 4.5.2): class centres
/// uniform in [0, 1]^dim, per-class, per-feature spreads sigma·U[0.5, 1.5], then every
/// feature min–max scaled to [0, 1]. Row r belongs to class r mod num_classes.
inline LabelledSet pca_like_set(int num_classes, int per_class, int dim, double sigma,
                                std::uint64_t seed) {
  Normal normal(seed);
  Eigen::MatrixXd centre(num_classes, dim), spread(num_classes, dim);
  for (int k = 0; k < num_classes; ++k)
    for (int f = 0; f < dim; ++f) {
      centre(k, f) = normal.uniform();
      spread(k, f) = sigma * (0.5 + normal.uniform());
    }
  const int n = num_classes * per_class;
  LabelledSet s{Eigen::MatrixXd(n, dim), Eigen::VectorXi(n)};
  for (int r = 0; r < n; ++r) {
    const int k = r % num_classes;
    for (int f = 0; f < dim; ++f) s.X(r, f) = centre(k, f) + spread(k, f) * normal();
    s.y[r] = k;
  }
  for (int f = 0; f < dim; ++f) {
    const double lo = s.X.col(f).minCoeff(), hi = s.X.col(f).maxCoeff();
    s.X.col(f) = (s.X.col(f).array() - lo) / (hi - lo);
  }
  return s;
}

/// Rows of `set` whose index i satisfies (i % folds == fold) == test.
inline LabelledSet fold_rows(const LabelledSet& set, int folds, int fold, bool test) {
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < set.X.rows(); ++i)
    if ((i % folds == fold) == test) rows.push_back(i);
  return {set.X(rows, Eigen::all), set.y(rows)};
}

}  // namespace isense::har::testing
