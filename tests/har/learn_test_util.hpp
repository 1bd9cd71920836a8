#pragma once
// Synthetic data and helpers shared by the har learning tests.
#include <Eigen/Core>
#include <random>
#include <sstream>
#include <string>

#include "isense/har/classifier.hpp"

namespace isense::har::testing {

struct Labeled {
  Eigen::MatrixXd X;
  Eigen::VectorXi y;
};

/// `per_class` points of each class around centers 4·separation apart on the axes: class k's
/// center is separation·(k+1) on axis k mod dim, and −separation·(k+1) for k ≥ dim, plus
/// isotropic Gaussian noise of standard deviation `sigma`. Rows are interleaved by class.
inline Labeled blobs(int classes, int per_class, int dim, double separation, double sigma,
                     unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  Labeled d{Eigen::MatrixXd(classes * per_class, dim), Eigen::VectorXi(classes * per_class)};
  for (int i = 0; i < per_class; ++i)
    for (int k = 0; k < classes; ++k) {
      const int r = i * classes + k;
      for (int j = 0; j < dim; ++j) d.X(r, j) = noise(rng);
      d.X(r, k % dim) += (k < dim ? 1.0 : -1.0) * separation * (1 + k / dim);
      d.y[r] = k;
    }
  return d;
}

/// The text of c.save().
inline std::string saved(const Classifier& c) {
  std::ostringstream out;
  c.save(out);
  return out.str();
}

}  // namespace isense::har::testing
