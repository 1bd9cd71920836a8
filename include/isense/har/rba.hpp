#pragma once
/// Rule-based algorithm (thesis Sec. 4.4.2.2): a CART binary decision tree, entropy impurity.
#include <Eigen/Core>
#include <vector>

#include "isense/har/classifier.hpp"

namespace isense::har {

/// Options of the tree that ClassifierOptions does not carry (the thesis gives none).
struct RbaOptions {
  int min_samples_leaf = 1;  ///< smallest leaf; 1 = grow until pure (no pruning, Sec. 4.4.2.2)
  void Validate() const;
};

/// Rules "is f_i ≤ η?" learnt by CART [115]: each node's split is the one, over all
/// features and all midpoints between consecutive distinct training values, that
/// minimises the children's entropy computed from class frequencies. The thesis describes
/// no pruning, so the maximal tree is grown: nodes split until pure, smaller than
/// 2·min_samples_leaf, or constant in every feature (a split with zero entropy decrease is
/// still taken when it is the best available, as in Breiman's T_max). scores() = class
/// frequencies of the leaf reached; predict() = the most frequent (ties: smaller index).
class Rba final : public Classifier {
 public:
  explicit Rba(const ClassifierOptions& options = {}, const RbaOptions& tree = {});
  std::string name() const override { return "rba"; }
  void fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) override;
  Eigen::MatrixXd scores(const Eigen::MatrixXd& X) const override;
  void save(std::ostream& out) const override;
  void load(std::istream& in) override;
  std::unique_ptr<Classifier> clone_unfitted() const override;
  int num_classes() const override { return static_cast<int>(counts_.cols()); }
  int num_features() const override { return num_features_; }

  /// The learnt rules, nodes in creation order (children after parents, root = 0).
  int num_nodes() const { return static_cast<int>(feature_.size()); }
  int node_feature(int node) const { return feature_[static_cast<std::size_t>(node)]; }  ///< −1 = leaf
  double node_threshold(int node) const { return threshold_[static_cast<std::size_t>(node)]; }
  int node_left(int node) const { return left_[static_cast<std::size_t>(node)]; }
  int node_right(int node) const { return right_[static_cast<std::size_t>(node)]; }
  /// Training class counts at a node.
  Eigen::RowVectorXd node_counts(int node) const { return counts_.row(node); }
  int depth() const;

 private:
  int leaf_of(const Eigen::MatrixXd& X, Eigen::Index row) const;
  ClassifierOptions options_;
  RbaOptions tree_options_;
  int num_features_ = 0;
  std::vector<int> feature_, left_, right_;
  std::vector<double> threshold_;
  Eigen::MatrixXd counts_;  ///< nodes × classes
};

}  // namespace isense::har
