#pragma once
/// Principal component analysis (thesis Sec. 4.4.1).
#include <Eigen/Core>
#include <iosfwd>

namespace isense::har {

struct Pca {
  Eigen::RowVectorXd mean;          ///< 1 × D
  Eigen::MatrixXd components;       ///< D × k, columns = eigenvectors, by decreasing variance
  Eigen::VectorXd explained_variance;  ///< k eigenvalues
  /// Fits on rows of X (N × D), keeping `dim` components (30 by default, Sec. 4.4.1).
  void fit(const Eigen::MatrixXd& X, int dim = 30);
  Eigen::MatrixXd transform(const Eigen::MatrixXd& X) const;  ///< (X - mean) · components
  void save(std::ostream& out) const;
  void load(std::istream& in);
};

}  // namespace isense::har
