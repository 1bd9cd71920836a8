#pragma once
/// Exact nearest-neighbour search under DTW (DTW₂, thesis Sec. 4.4.2.5): the training
/// sequences with the data their lower bounds need.
#include <Eigen/Core>
#include <vector>

namespace isense::har {

class DtwIndex {
 public:
  /// Rows of X are the sequences; labels in [0, num_classes); window as dtw_distance.
  DtwIndex(const Eigen::MatrixXd& X, const Eigen::VectorXi& labels, int num_classes, int window);

  /// Nearest training sequence of the query q (length()) — over all sequences
  /// (per_class = false: best[0], arg[0]; ties to the smaller class label) or per class
  /// (per_class = true: best[c], arg[c] for every class; +∞ and −1 for an empty class).
  void search(const double* q, bool per_class, double* best, int* arg) const;

  int length() const { return n_; }

 private:
  struct Query;
  double threshold(const double* best, int j, bool per_class) const;
  void consider(Query& q, int j, bool per_class, double* best, int* arg) const;
  void flush(Query& q, bool per_class, double* best, int* arg) const;
  const double* seq(int j) const { return &seq_[std::size_t(j) * std::size_t(n_)]; }
  bool banded() const { return w_ < n_ - 1; }
  int n_, w_, num_classes_, size_;
  std::vector<double> seq_;            ///< size × n, row-major
  std::vector<double> upper_, lower_;  ///< band envelopes (only with a band)
  std::vector<int> label_;
};

}  // namespace isense::har
