#include "har/cart_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace isense::har::detail {
namespace {

struct Split {
  double cost = std::numeric_limits<double>::infinity();  ///< Σ_children n·H (nats)
  int feature = -1;
  Eigen::Index last_left = -1;  ///< position (in that feature's order) of the last left vector
};

struct NodeTask {
  int node;
  Eigen::Index begin, end;
};

class Grower {
 public:
  Grower(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes, int min_leaf)
      : X_(X), y_(y), c_(num_classes), min_leaf_(min_leaf) {
    const Eigen::Index n = X.rows();
    xlogx_.resize(static_cast<std::size_t>(n) + 1);
    for (Eigen::Index i = 0; i <= n; ++i)
      xlogx_[static_cast<std::size_t>(i)] = i > 0 ? double(i) * std::log(double(i)) : 0.0;
    order_.resize(static_cast<std::size_t>(X.cols()));
    for (Eigen::Index f = 0; f < X.cols(); ++f) {
      auto& o = order_[static_cast<std::size_t>(f)];
      o.resize(static_cast<std::size_t>(n));
      std::iota(o.begin(), o.end(), Eigen::Index{0});
      std::stable_sort(o.begin(), o.end(),
                       [&](Eigen::Index a, Eigen::Index b) { return X(a, f) < X(b, f); });
    }
    goes_left_.resize(static_cast<std::size_t>(n));
    buffer_.resize(static_cast<std::size_t>(n));
  }

  CartTree grow() {
    std::vector<NodeTask> stack{{add_node(), 0, X_.rows()}};
    std::vector<double> counts;
    while (!stack.empty()) {
      const NodeTask t = stack.back();
      stack.pop_back();
      count_classes(t, counts);
      std::copy(counts.begin(), counts.end(), counts_.begin() + std::ptrdiff_t(t.node) * c_);
      const Eigen::Index n = t.end - t.begin;
      const bool pure = std::count_if(counts.begin(), counts.end(), [](double v) { return v > 0; }) <= 1;
      if (pure || n < 2 * Eigen::Index{min_leaf_}) continue;
      const Split s = best_split(t, counts);
      if (s.feature < 0) continue;  // every feature constant on this node
      const Eigen::Index mid = apply_split(t, s);
      const int l = add_node(), r = add_node();
      tree_.feature[std::size_t(t.node)] = s.feature;
      tree_.left[std::size_t(t.node)] = l;
      tree_.right[std::size_t(t.node)] = r;
      stack.push_back({r, mid, t.end});
      stack.push_back({l, t.begin, mid});
    }
    tree_.counts = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic,
                                                   Eigen::RowMajor>>(counts_.data(), tree_.size(), c_);
    return std::move(tree_);
  }

 private:
  int add_node() {
    tree_.feature.push_back(-1);
    tree_.threshold.push_back(0.0);
    tree_.left.push_back(-1);
    tree_.right.push_back(-1);
    counts_.resize(counts_.size() + std::size_t(c_), 0.0);
    return tree_.size() - 1;
  }

  void count_classes(const NodeTask& t, std::vector<double>& counts) const {
    counts.assign(std::size_t(c_), 0.0);
    for (Eigen::Index p = t.begin; p < t.end; ++p) counts[std::size_t(y_[order_[0][std::size_t(p)]])] += 1.0;
  }

  double xlogx(int v) const { return xlogx_[std::size_t(v)]; }

  /// One sweep per feature over its sorted order: moving a vector from right to left
  /// updates S = Σ_k n_k log n_k of both sides in O(1); n·H = n log n − S.
  Split best_split(const NodeTask& t, const std::vector<double>& counts) {
    Split best;
    const int n = int(t.end - t.begin);
    std::vector<int> left(static_cast<std::size_t>(c_)), right(static_cast<std::size_t>(c_));
    for (Eigen::Index f = 0; f < X_.cols(); ++f) {
      const auto& o = order_[std::size_t(f)];
      std::fill(left.begin(), left.end(), 0);
      double s_left = 0.0, s_right = 0.0;
      for (int k = 0; k < c_; ++k) {
        right[std::size_t(k)] = int(counts[std::size_t(k)]);
        s_right += xlogx(right[std::size_t(k)]);
      }
      for (int m = 1; m < n; ++m) {  // m = vectors on the left after this step
        const Eigen::Index p = t.begin + m - 1;
        const auto k = std::size_t(y_[o[std::size_t(p)]]);
        s_left += xlogx(left[k] + 1) - xlogx(left[k]);
        s_right += xlogx(right[k] - 1) - xlogx(right[k]);
        ++left[k];
        --right[k];
        if (m < min_leaf_ || n - m < min_leaf_) continue;
        if (!(X_(o[std::size_t(p)], f) < X_(o[std::size_t(p) + 1], f))) continue;
        const double cost = xlogx(m) - s_left + xlogx(n - m) - s_right;
        if (cost < best.cost) best = {cost, int(f), p};
      }
    }
    return best;
  }

  /// Sets the node's threshold and stable-partitions every feature's order; returns the
  /// first position of the right child.
  Eigen::Index apply_split(const NodeTask& t, const Split& s) {
    const auto& o = order_[std::size_t(s.feature)];
    const double a = X_(o[std::size_t(s.last_left)], s.feature);
    const double b = X_(o[std::size_t(s.last_left) + 1], s.feature);
    double eta = a + 0.5 * (b - a);  // midpoint; never rounds up to b
    if (!(eta < b)) eta = a;
    tree_.threshold[std::size_t(t.node)] = eta;
    for (Eigen::Index p = t.begin; p < t.end; ++p) goes_left_[std::size_t(o[std::size_t(p)])] = p <= s.last_left;
    for (auto& of : order_) {
      auto* out_left = &of[std::size_t(t.begin)];
      std::size_t nr = 0;
      for (Eigen::Index p = t.begin; p < t.end; ++p) {
        const Eigen::Index i = of[std::size_t(p)];
        if (goes_left_[std::size_t(i)]) *out_left++ = i;
        else buffer_[nr++] = i;
      }
      std::copy(buffer_.begin(), buffer_.begin() + std::ptrdiff_t(nr), out_left);
    }
    return s.last_left + 1;
  }

  const Eigen::MatrixXd& X_;
  const Eigen::VectorXi& y_;
  int c_;
  int min_leaf_;
  std::vector<double> xlogx_;
  std::vector<std::vector<Eigen::Index>> order_;  ///< per feature, node ranges sorted
  std::vector<char> goes_left_;
  std::vector<Eigen::Index> buffer_;
  std::vector<double> counts_;  ///< nodes × classes, row-major
  CartTree tree_;
};

}  // namespace

CartTree grow_cart_tree(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes,
                        int min_samples_leaf) {
  return Grower(X, y, num_classes, min_samples_leaf).grow();
}

}  // namespace isense::har::detail
