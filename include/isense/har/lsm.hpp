#pragma once
/// Least squares method (thesis Sec. 4.4.2.3): nearest class mean, Eq. 4.2.
#include <Eigen/Core>

#include "isense/har/classifier.hpp"

namespace isense::har {

/// Each class is represented by its mean training vector e_i; a test vector f goes to the
/// class with the smallest D_i² = Σ_n (f_n − e_in)² (Eq. 4.2). scores() = −D_i²; a class
/// with no training samples scores numeric_limits<double>::lowest() and is never predicted.
/// Ties go to the smaller class index.
class Lsm final : public Classifier {
 public:
  explicit Lsm(const ClassifierOptions& options = {});
  std::string name() const override { return "lsm"; }
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) override;
  Eigen::MatrixXd scores(const Eigen::MatrixXd& X) const override;
  void save(std::ostream& out) const override;
  void load(std::istream& in) override;
  std::unique_ptr<Classifier> clone_unfitted() const override;
  int num_classes() const override { return static_cast<int>(means_.rows()); }
  int num_features() const override { return static_cast<int>(means_.cols()); }

  /// num_classes × D class means (zero rows for absent classes).
  const Eigen::MatrixXd& means() const { return means_; }
  /// Training samples per class.
  const Eigen::VectorXi& counts() const { return counts_; }

 private:
  ClassifierOptions options_;
  Eigen::MatrixXd means_;
  Eigen::VectorXi counts_;
};

}  // namespace isense::har
