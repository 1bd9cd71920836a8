#pragma once
/// save()/load() of per-class Gaussian models (Bdm, Rqda): class counts, means, ridges and
/// the packed lower Cholesky factors of the class covariances. Private to har.
#include <Eigen/Core>
#include <iosfwd>
#include <string>
#include <vector>

namespace isense::har::detail {

struct GaussianClasses {
  Eigen::VectorXi counts;            ///< training vectors per class; 0 = absent class
  Eigen::MatrixXd means;             ///< classes × D
  Eigen::VectorXd ridges;            ///< per class, added to the covariance's diagonal
  std::vector<Eigen::MatrixXd> chol; ///< per class L (D × D lower), empty for absent classes
};

void save_gaussian_classes(std::ostream& out, const std::string& name, int version, const Eigen::VectorXi& counts,
                           const Eigen::MatrixXd& means, const Eigen::VectorXd& ridges,
                           const std::vector<Eigen::MatrixXd>& chol);

/// Throws core::InputError (ModelReader::fail) for a truncated or corrupt record, no
/// populated class, a non-finite value, a negative ridge or a pivot ≤ 0.
GaussianClasses load_gaussian_classes(std::istream& in, const std::string& name, int version);

}  // namespace isense::har::detail
