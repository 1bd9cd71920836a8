#include "isense/har/rba.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <limits>
#include <ostream>

#include "har/cart_tree.hpp"
#include "har/learn_common.hpp"
#include "har/model_io.hpp"
#include "isense/core/error.hpp"

namespace isense::har {
namespace {

constexpr int kModelVersion = 1;

Eigen::VectorXi to_eigen(const std::vector<int>& v) {
  return Eigen::Map<const Eigen::VectorXi>(v.data(), static_cast<Eigen::Index>(v.size()));
}
std::vector<int> to_std(const Eigen::VectorXi& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

void RbaOptions::Validate() const {
  if (min_samples_leaf < 1) throw core::OptionError("min_samples_leaf", "must be ≥ 1");
}

Rba::Rba(const ClassifierOptions& options, const RbaOptions& tree)
    : options_(options), tree_options_(tree) {
  options_.Validate();
  tree_options_.Validate();
}

void Rba::fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) {
  detail::check_training_set(X, y, num_classes, "rba");
  detail::CartTree t = detail::grow_cart_tree(X, y, num_classes, tree_options_.min_samples_leaf);
  num_features_ = static_cast<int>(X.cols());
  feature_ = std::move(t.feature);
  threshold_ = std::move(t.threshold);
  left_ = std::move(t.left);
  right_ = std::move(t.right);
  counts_ = std::move(t.counts);
}

int Rba::leaf_of(const Eigen::MatrixXd& X, Eigen::Index row) const {
  int node = 0;
  while (node_feature(node) >= 0)
    node = X(row, node_feature(node)) <= node_threshold(node) ? node_left(node) : node_right(node);
  return node;
}

Eigen::MatrixXd Rba::scores(const Eigen::MatrixXd& X) const {
  detail::check_query(X, num_features(), "rba");
  Eigen::MatrixXd s(X.rows(), num_classes());
  detail::for_row_blocks(X.rows(), options_.threads, [&](Eigen::Index begin, Eigen::Index end) {
    for (Eigen::Index i = begin; i < end; ++i) {
      const int leaf = leaf_of(X, i);
      s.row(i) = counts_.row(leaf) / counts_.row(leaf).sum();
    }
  }, 1024);
  return s;
}

int Rba::depth() const {
  std::vector<int> d(feature_.size(), 0);
  int deepest = 0;
  for (int n = 0; n < num_nodes(); ++n)  // children come after parents
    if (node_feature(n) >= 0) {
      d[std::size_t(node_left(n))] = d[std::size_t(node_right(n))] = d[std::size_t(n)] + 1;
      deepest = std::max(deepest, d[std::size_t(n)] + 1);
    }
  return deepest;
}

void Rba::save(std::ostream& out) const {
  detail::ModelWriter w(out, "rba", kModelVersion);
  w.count("classes", num_classes());
  w.count("features", num_features_);
  w.count("nodes", num_nodes());
  w.ints("feature", to_eigen(feature_));
  w.ints("left", to_eigen(left_));
  w.ints("right", to_eigen(right_));
  w.matrix("threshold", Eigen::Map<const Eigen::VectorXd>(threshold_.data(), num_nodes()));
  w.matrix("counts", counts_);
  w.finish();
}

void Rba::load(std::istream& in) {
  detail::ModelReader r(in, "rba", kModelVersion);
  const auto c = r.count("classes", 1, std::numeric_limits<int>::max());
  const auto d = r.count("features", 1, std::numeric_limits<int>::max());
  const auto n = r.count("nodes", 1, std::numeric_limits<int>::max());
  const int last = static_cast<int>(n - 1);
  std::vector<int> feature = to_std(r.ints("feature", n, -1, static_cast<int>(d - 1)));
  std::vector<int> left = to_std(r.ints("left", n, -1, last));
  std::vector<int> right = to_std(r.ints("right", n, -1, last));
  const Eigen::MatrixXd threshold = r.matrix("threshold", n, 1);
  Eigen::MatrixXd counts = r.matrix("counts", n, c);
  r.finish();
  // Children after parents makes every path finite; leaves need a class distribution.
  for (int k = 0; k < n; ++k) {
    const auto i = std::size_t(k);
    const bool leaf = feature[i] < 0;
    if (leaf && (left[i] != -1 || right[i] != -1)) r.fail("leaf " + std::to_string(k) + " has children");
    if (!leaf && (left[i] <= k || right[i] <= k)) r.fail("node " + std::to_string(k) + " has bad children");
    if (!std::isfinite(threshold(k, 0))) r.fail("non-finite threshold");
    if (!counts.row(k).allFinite() || (counts.row(k).array() < 0).any() ||
        (leaf && !(counts.row(k).sum() > 0)))
      r.fail("bad class counts at node " + std::to_string(k));
  }
  num_features_ = static_cast<int>(d);
  feature_ = std::move(feature);
  left_ = std::move(left);
  right_ = std::move(right);
  threshold_.assign(threshold.data(), threshold.data() + n);
  counts_ = std::move(counts);
}

std::unique_ptr<Classifier> Rba::clone_unfitted() const {
  return std::make_unique<Rba>(options_, tree_options_);
}

}  // namespace isense::har
