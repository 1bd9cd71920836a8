#include "har/class_means.hpp"

namespace isense::har::detail {

ClassMeans class_means(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) {
  ClassMeans m;
  m.means = Eigen::MatrixXd::Zero(num_classes, X.cols());
  m.counts = Eigen::VectorXi::Zero(num_classes);
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    m.means.row(y[i]) += X.row(i);
    ++m.counts[y[i]];
  }
  for (int c = 0; c < num_classes; ++c)
    if (m.counts[c] > 0) m.means.row(c) /= static_cast<double>(m.counts[c]);
  return m;
}

}  // namespace isense::har::detail
