#pragma once
/// Dynamic time warping classifiers (thesis Sec. 4.4.2.5): each feature vector is treated
/// as a sequence and compared with the DTW distance, cost |a_i − b_j| per matched pair.
#include <Eigen/Core>
#include <vector>

#include "isense/har/classifier.hpp"

namespace isense::har {

/// DTW distance between two length-n sequences: the least sum of |a_i − b_j| over warping
/// paths from (0, 0) to (n−1, n−1) with steps (1,0), (0,1), (1,1), restricted to
/// |i − j| ≤ window (Sakoe–Chiba band; window < 0 or ≥ n−1 = unconstrained, 0 = the L1
/// distance Σ|a_i − b_i|). Early abandoning: returns +∞ as soon as the minimum of a DP row
/// exceeds abandon_above (pass +∞ to disable); any finite result is bit-identical to the
/// naive O(n²) recursion D(i,j) = |a_i − b_j| + min(D(i−1,j−1), D(i−1,j), D(i,j−1)).
/// Throws std::invalid_argument if n < 1 or a pointer is null.
double dtw_distance(const double* a, const double* b, int n, int window,
                    double abandon_above);

/// DTW₁: the distance from the test vector to each class's mean training vector; the
/// nearest class wins (ties: smaller index). scores() = −distance; a class without
/// training samples scores numeric_limits<double>::lowest() and is never predicted.
class Dtw1 final : public Classifier {
 public:
  explicit Dtw1(const ClassifierOptions& options = {});
  std::string name() const override { return "dtw1"; }
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) override;
  Eigen::MatrixXd scores(const Eigen::MatrixXd& X) const override;
  void save(std::ostream& out) const override;
  void load(std::istream& in) override;
  std::unique_ptr<Classifier> clone_unfitted() const override;
  int num_classes() const override { return static_cast<int>(means_.rows()); }
  int num_features() const override { return static_cast<int>(means_.cols()); }
  const Eigen::MatrixXd& means() const { return means_; }

 private:
  ClassifierOptions options_;
  Eigen::MatrixXd means_;
  Eigen::VectorXi counts_;
};

class DtwIndex;  // private: training sequences with their lower-bound data

/// DTW₂: 1-nearest neighbour under DTW over all training vectors (ties: smaller class
/// index). predict() evaluates the 8 training vectors nearest in L1 (an upper bound on
/// DTW) first, prunes the rest with LB_Kim (and LB_Keogh both ways when a band is set),
/// and runs the DP 16 candidates at a time (SIMD lanes, early abandoning), in parallel over
/// test vectors; the answer equals brute force. scores() = −(the distance to each class's
/// nearest training vector), found with one pruning threshold per class (slower than
/// predict(); use it for ROC). See docs/har_classifiers.md.
class Dtw2 final : public Classifier {
 public:
  explicit Dtw2(const ClassifierOptions& options = {});
  ~Dtw2() override;
  Dtw2(const Dtw2&) = delete;
  Dtw2& operator=(const Dtw2&) = delete;
  std::string name() const override { return "dtw2"; }
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) override;
  Eigen::MatrixXd scores(const Eigen::MatrixXd& X) const override;
  Eigen::VectorXi predict(const Eigen::MatrixXd& X) const override;
  void save(std::ostream& out) const override;
  void load(std::istream& in) override;
  std::unique_ptr<Classifier> clone_unfitted() const override;
  int num_classes() const override { return num_classes_; }
  int num_features() const override { return static_cast<int>(train_.cols()); }

  /// Index of the nearest training vector of each row of X, and its DTW distance.
  struct Nearest {
    Eigen::VectorXi index;
    Eigen::VectorXd distance;
  };
  Nearest nearest(const Eigen::MatrixXd& X) const;

 private:
  void build_index();
  ClassifierOptions options_;
  int num_classes_ = 0;
  Eigen::MatrixXd train_;
  Eigen::VectorXi labels_;
  std::unique_ptr<DtwIndex> index_;
};

}  // namespace isense::har
