#pragma once
/// Growing a CART classification tree with entropy impurity (thesis Sec. 4.4.2.2, [115]).
#include <Eigen/Core>
#include <vector>

namespace isense::har::detail {

/// Nodes in creation order; children always have larger indices than their parent.
struct CartTree {
  std::vector<int> feature;       ///< split feature, −1 for a leaf
  std::vector<double> threshold;  ///< go left iff x[feature] ≤ threshold
  std::vector<int> left, right;   ///< child indices, −1 for a leaf
  Eigen::MatrixXd counts;         ///< nodes × classes: training class counts at each node

  int size() const { return static_cast<int>(feature.size()); }
};

/// Grows the maximal tree (Breiman's T_max): a node is split while it is impure, holds at
/// least 2·min_samples_leaf vectors and some "f_i ≤ η" (η a midpoint between consecutive
/// distinct values, both sides ≥ min_samples_leaf) exists; the split chosen minimises the
/// children's weighted entropy (ties: lower feature, then lower η). Each feature is sorted
/// once at the root and the order is carried to the children by stable partitioning, so a
/// level of the tree costs O(D·N).
CartTree grow_cart_tree(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes,
                        int min_samples_leaf);

}  // namespace isense::har::detail
