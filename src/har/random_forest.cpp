#include "isense/har/random_forest.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <istream>
#include <limits>
#include <numeric>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "har/learn_common.hpp"
#include "har/model_io.hpp"
#include "isense/core/parallel.hpp"

namespace isense::har {
namespace {

// Growing: every feature is sorted once (presort); a node then sweeps only its sampled
// features in value order, either by filtering the global order (large nodes) or by
// sorting its own (rank, row) keys (small nodes). Ranks stand in for values, so the hot
// loops compare narrow integers; thresholds are still exact midpoints of the values.

constexpr int kModelVersion = 1;
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// A node holding at least N / kScanRatio distinct rows sweeps each tried feature's global
// order (O(N), sequential) rather than sorting its own rows (O(n log n)); the optimum was
// flat between 32 and 96 on the 7,980 × 1,170 activity features.
constexpr std::size_t kScanRatio = 32;

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Every feature sorted once for all trees. Idx (uint16 when N < 65,536, else uint32) holds
/// a row, a rank or a bootstrap multiplicity; narrow entries keep the tables in cache. Per
/// feature f (blocks of n entries): sorted[f·n + p] = (row, rank) at sorted position p,
/// rank[f·n + i] = dense rank of X(i, f) among the feature's distinct values, and
/// value[value_begin[f] + r] = the value of rank r.
template <class Idx>
struct Presorted {
  struct Entry {
    Idx row, rank;
  };
  std::size_t n = 0, d = 0;
  std::vector<Entry> sorted;
  std::vector<Idx> rank;
  std::vector<double> value;
  std::vector<std::size_t> value_begin;
};

template <class Idx>
Presorted<Idx> presort(const Eigen::MatrixXd& X, unsigned threads) {
  Presorted<Idx> p;
  p.n = static_cast<std::size_t>(X.rows());
  p.d = static_cast<std::size_t>(X.cols());
  const std::size_t n = p.n;
  p.sorted.resize(n * p.d);
  p.rank.resize(n * p.d);
  std::vector<std::vector<double>> values(p.d);
  core::parallel_for(
      p.d,
      [&](std::size_t f) {
        // (value, row) pairs sort faster than rows compared through X.
        std::vector<std::pair<double, Idx>> col(n);
        const double* x = X.col(static_cast<Eigen::Index>(f)).data();
        for (std::size_t i = 0; i < n; ++i) col[i] = {x[i], static_cast<Idx>(i)};
        std::sort(col.begin(), col.end());
        auto* sorted = &p.sorted[f * n];
        Idx* rank = &p.rank[f * n];
        auto& v = values[f];
        for (std::size_t q = 0; q < n; ++q) {
          if (v.empty() || v.back() < col[q].first) v.push_back(col[q].first);
          const auto r = static_cast<Idx>(v.size() - 1);
          sorted[q] = {col[q].second, r};
          rank[col[q].second] = r;
        }
      },
      threads);
  p.value_begin.resize(p.d + 1, 0);
  for (std::size_t f = 0; f < p.d; ++f) p.value_begin[f + 1] = p.value_begin[f] + values[f].size();
  p.value.reserve(p.value_begin[p.d]);
  for (auto& v : values) p.value.insert(p.value.end(), v.begin(), v.end());
  return p;
}

/// One tree in tree-local indices (children after their parent, root = 0).
struct Tree {
  std::vector<int> feature, left, right, leaf;
  std::vector<double> threshold;
  std::vector<double> probs;  ///< leaves × classes, row-major
};

template <class Idx>
class TreeGrower {
 public:
  TreeGrower(const Presorted<Idx>& p, const Eigen::VectorXi& y, int num_classes,
             int max_features, int min_leaf)
      : p_(p), y_(y.data()), c_(num_classes), mtry_(max_features), min_leaf_(min_leaf) {}

  Tree grow(std::uint64_t seed, bool bootstrap) {
    detail::Rng rng(seed);
    const std::size_t n = p_.n;
    weight_.assign(n, 0);
    if (bootstrap) {
      for (std::size_t k = 0; k < n; ++k) ++weight_[rng.below(n)];
    } else {
      std::fill(weight_.begin(), weight_.end(), 1);
    }
    samples_.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (weight_[i] > 0) samples_.push_back(static_cast<Idx>(i));
    node_weight_.assign(n, 0);
    perm_.resize(p_.d);
    std::iota(perm_.begin(), perm_.end(), std::uint32_t{0});
    keys_.reserve(samples_.size());
    counts_.resize(std::size_t(c_));
    left_.resize(std::size_t(c_));
    right_.resize(std::size_t(c_));
    tree_ = {};

    std::vector<Task> stack{{add_node(), 0, samples_.size()}};
    while (!stack.empty()) {
      const Task t = stack.back();
      stack.pop_back();
      std::fill(counts_.begin(), counts_.end(), 0);
      long long total = 0;
      for (std::size_t s = t.begin; s < t.end; ++s) {
        const Idx i = samples_[s];
        counts_[std::size_t(y_[i])] += weight_[i];
        total += weight_[i];
      }
      const auto classes_present =
          std::count_if(counts_.begin(), counts_.end(), [](long long v) { return v > 0; });
      Split best;
      if (classes_present > 1 && total >= 2 * static_cast<long long>(min_leaf_))
        best = best_split(t, total, rng);
      if (best.feature < 0) {
        make_leaf(t.node, total);
        continue;
      }
      const Idx* rk = &p_.rank[std::size_t(best.feature) * n];
      const auto mid = std::partition(samples_.begin() + std::ptrdiff_t(t.begin),
                                      samples_.begin() + std::ptrdiff_t(t.end),
                                      [&](Idx i) { return rk[i] <= best.last_left; }) -
                       samples_.begin();
      const std::size_t vb = p_.value_begin[std::size_t(best.feature)];
      const double a = p_.value[vb + best.last_left], b = p_.value[vb + best.first_right];
      double eta = a + 0.5 * (b - a);  // midpoint; never rounds up to b
      if (!(eta < b)) eta = a;
      const int l = add_node(), r = add_node();
      const auto node = std::size_t(t.node);
      tree_.feature[node] = best.feature;
      tree_.threshold[node] = eta;
      tree_.left[node] = l;
      tree_.right[node] = r;
      stack.push_back({r, std::size_t(mid), t.end});
      stack.push_back({l, t.begin, std::size_t(mid)});
    }
    return std::move(tree_);
  }

 private:
  /// Sort key of the small-node path: (rank, row) in one integer.
  using Key = std::conditional_t<sizeof(Idx) <= 2, std::uint32_t, std::uint64_t>;
  static constexpr int kRowBits = 8 * sizeof(Idx);

  struct Task {
    int node;
    std::size_t begin, end;  ///< range of samples_
  };
  struct Split {
    double score = -std::numeric_limits<double>::infinity();  ///< Σ_children Σ_k n_k² / n
    int feature = -1;
    std::size_t last_left = 0, first_right = 0;  ///< ranks either side of η
  };

  int add_node() {
    tree_.feature.push_back(-1);
    tree_.threshold.push_back(0.0);
    tree_.left.push_back(-1);
    tree_.right.push_back(-1);
    tree_.leaf.push_back(-1);
    return static_cast<int>(tree_.feature.size()) - 1;
  }

  void make_leaf(int node, long long total) {
    tree_.leaf[std::size_t(node)] = static_cast<int>(tree_.probs.size() / std::size_t(c_));
    for (const long long v : counts_)
      tree_.probs.push_back(static_cast<double>(v) / static_cast<double>(total));
  }

  /// Draws features (partial Fisher–Yates over perm_) until mtry_ are tried and some
  /// valid split was seen, or all are tried.
  Split best_split(const Task& t, long long total, detail::Rng& rng) {
    Split best;
    const bool scan = (t.end - t.begin) * kScanRatio >= p_.n;
    if (scan)
      for (std::size_t s = t.begin; s < t.end; ++s) {
        const Idx i = samples_[s];
        node_weight_[i] = weight_[i];
      }
    bool found = false;
    for (std::size_t j = 0; j < p_.d; ++j) {
      if (found && j >= std::size_t(mtry_)) break;
      std::swap(perm_[j], perm_[j + rng.below(p_.d - j)]);
      const std::uint32_t f = perm_[j];
      found |= scan ? sweep_global(t, f, total, best) : sweep_sorted(t, f, total, best);
    }
    if (scan)
      for (std::size_t s = t.begin; s < t.end; ++s) node_weight_[samples_[s]] = 0;
    return best;
  }

  /// Sweep state: rows move from right to left in increasing rank; Σ_k n_k² of each side
  /// is updated in O(1), so every boundary's Gini score costs O(1).
  struct Sweep {
    long long n_left = 0, n_right = 0, sq_left = 0, sq_right = 0;
    std::size_t prev = 0;
    bool found = false;
  };

  void start(Sweep& s, long long total) {
    std::fill(left_.begin(), left_.end(), 0);
    std::copy(counts_.begin(), counts_.end(), right_.begin());
    s.n_right = total;
    for (const long long v : counts_) s.sq_right += v * v;
  }

  void step(Sweep& s, std::uint32_t feature, std::size_t rank, std::size_t row, long long w,
            Split& best) {
    if (s.n_left > 0 && rank != s.prev && s.n_left >= min_leaf_ && s.n_right >= min_leaf_) {
      s.found = true;
      const double score = static_cast<double>(s.sq_left) / static_cast<double>(s.n_left) +
                           static_cast<double>(s.sq_right) / static_cast<double>(s.n_right);
      if (score > best.score) best = {score, static_cast<int>(feature), s.prev, rank};
    }
    const auto k = std::size_t(y_[row]);
    s.sq_left += (2 * left_[k] + w) * w;
    s.sq_right -= (2 * right_[k] - w) * w;
    left_[k] += w;
    right_[k] -= w;
    s.n_left += w;
    s.n_right -= w;
    s.prev = rank;
  }

  /// Large node: walk the feature's global order, keeping the node's rows.
  bool sweep_global(const Task& t, std::uint32_t f, long long total, Split& best) {
    const auto* sorted = &p_.sorted[std::size_t(f) * p_.n];
    Sweep s;
    start(s, total);
    std::size_t remaining = t.end - t.begin;
    for (std::size_t q = 0; remaining > 0; ++q) {
      const auto e = sorted[q];
      const Idx w = node_weight_[e.row];
      if (w == 0) continue;
      step(s, f, e.rank, e.row, w, best);
      --remaining;
    }
    return s.found;
  }

  /// Small node: sort its rows by (rank, row).
  bool sweep_sorted(const Task& t, std::uint32_t f, long long total, Split& best) {
    const Idx* rk = &p_.rank[std::size_t(f) * p_.n];
    keys_.clear();
    Idx lo = std::numeric_limits<Idx>::max(), hi = 0;
    for (std::size_t s = t.begin; s < t.end; ++s) {
      const Idx i = samples_[s], r = rk[i];
      lo = std::min(lo, r);
      hi = std::max(hi, r);
      keys_.push_back(static_cast<Key>(Key{r} << kRowBits | i));
    }
    if (lo == hi) return false;  // constant on this node
    std::sort(keys_.begin(), keys_.end());
    Sweep s;
    start(s, total);
    constexpr Key kRowMask = std::numeric_limits<Idx>::max();
    for (const Key k : keys_) {
      const std::size_t row = k & kRowMask;
      step(s, f, std::size_t(k >> kRowBits), row, weight_[row], best);
    }
    return s.found;
  }

  const Presorted<Idx>& p_;
  const int* y_;
  int c_, mtry_, min_leaf_;
  std::vector<Idx> weight_;          ///< bootstrap multiplicity per training row
  std::vector<Idx> node_weight_;     ///< weight_ on the scanned node's rows, else 0
  std::vector<Idx> samples_;         ///< rows drawn at least once, grouped by node
  std::vector<std::uint32_t> perm_;  ///< feature draw order
  std::vector<Key> keys_;
  std::vector<long long> counts_, left_, right_;
  Tree tree_;
};

/// Trees built in parallel; tree t's generator is seeded from (seed, t) alone.
template <class Idx>
std::vector<Tree> grow_forest(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes,
                              int max_features, const ClassifierOptions& o, bool bootstrap) {
  const Presorted<Idx> p = presort<Idx>(X, o.threads);
  std::vector<Tree> trees(static_cast<std::size_t>(o.rf_trees));
  const std::uint64_t base = splitmix64(o.seed);
  core::parallel_for(
      trees.size(),
      [&](std::size_t t) {
        TreeGrower<Idx> g(p, y, num_classes, max_features, o.rf_min_samples_leaf);
        trees[t] = g.grow(splitmix64(base + t), bootstrap);
      },
      o.threads);
  return trees;
}

}  // namespace

RandomForest::RandomForest(const ClassifierOptions& options, bool bootstrap)
    : options_(options), bootstrap_(bootstrap) {
  options_.Validate();
}

void RandomForest::fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) {
  detail::check_training_set(X, y, num_classes, "rf");
  if (X.rows() > std::numeric_limits<int>::max() || X.cols() > std::numeric_limits<int>::max())
    throw std::invalid_argument("rf: X too large");
  const int d = static_cast<int>(X.cols());
  int mtry = options_.rf_max_features;
  if (mtry == 0) mtry = static_cast<int>(std::lround(std::sqrt(static_cast<double>(d))));
  mtry = std::clamp(mtry, 1, d);

  const std::vector<Tree> trees =
      X.rows() < 65536
          ? grow_forest<std::uint16_t>(X, y, num_classes, mtry, options_, bootstrap_)
          : grow_forest<std::uint32_t>(X, y, num_classes, mtry, options_, bootstrap_);
  std::size_t total_nodes = 0;
  for (const Tree& t : trees) total_nodes += t.feature.size();
  if (total_nodes > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::length_error("rf: the forest has more than 2^31 - 1 nodes");
  std::vector<Node> nodes;
  nodes.reserve(total_nodes);
  std::vector<int> roots{0};
  std::vector<double> probs;
  for (const Tree& t : trees) {
    const int offset = roots.back();
    const int leaf_offset = static_cast<int>(probs.size() / std::size_t(num_classes));
    for (std::size_t i = 0; i < t.feature.size(); ++i) {
      const bool leaf = t.feature[i] < 0;
      nodes.push_back({t.threshold[i], t.feature[i], leaf ? -1 : offset + t.left[i],
                       leaf ? -1 : offset + t.right[i], leaf ? leaf_offset + t.leaf[i] : -1});
    }
    probs.insert(probs.end(), t.probs.begin(), t.probs.end());
    roots.push_back(static_cast<int>(nodes.size()));
  }
  nodes_ = std::move(nodes);
  roots_ = std::move(roots);
  probs_ = std::move(probs);
  num_classes_ = num_classes;
  num_features_ = d;
}

Eigen::MatrixXd RandomForest::scores(const Eigen::MatrixXd& X) const {
  detail::check_query(X, num_features_, "rf");
  const auto c = static_cast<std::size_t>(num_classes_);
  const int trees = num_trees();
  Eigen::MatrixXd out(X.rows(), num_classes_);
  // Trees outer, rows inner: a tree stays in cache for the whole block. Each row adds its
  // leaves in tree order, so the result does not depend on the thread count.
  detail::for_row_blocks(X.rows(), options_.threads, [&](Eigen::Index begin, Eigen::Index end) {
    std::vector<double> acc(static_cast<std::size_t>(end - begin) * c, 0.0);
    const double* x = X.data();
    const Eigen::Index stride = X.rows();
    for (int t = 0; t < trees; ++t) {
      const Node* root = &nodes_[std::size_t(roots_[std::size_t(t)])];
      for (Eigen::Index r = begin; r < end; ++r) {
        const Node* nd = root;
        while (nd->feature >= 0) {
          const bool go_left = x[nd->feature * stride + r] <= nd->threshold;
          nd = &nodes_[std::size_t(go_left ? nd->left : nd->right)];
        }
        const double* pr = &probs_[std::size_t(nd->leaf) * c];
        double* a = &acc[std::size_t(r - begin) * c];
        for (std::size_t k = 0; k < c; ++k) a[k] += pr[k];
      }
    }
    for (Eigen::Index r = begin; r < end; ++r)
      for (std::size_t k = 0; k < c; ++k)
        out(r, Eigen::Index(k)) = acc[std::size_t(r - begin) * c + k] / trees;
  });
  return out;
}

Eigen::RowVectorXd RandomForest::leaf_probabilities(int node) const {
  const Node& nd = at(node);
  if (nd.leaf < 0) return {};
  const std::size_t c = static_cast<std::size_t>(num_classes_);
  return Eigen::Map<const Eigen::RowVectorXd>(&probs_[std::size_t(nd.leaf) * c], num_classes_);
}

// Child indices are written tree-local, so each tree reads as a self-contained array.
void RandomForest::save(std::ostream& out) const {
  if (num_features_ == 0) throw std::logic_error("rf: not fitted");
  const auto m = static_cast<Eigen::Index>(nodes_.size());
  Eigen::VectorXi sizes(num_trees()), feature(m), left(m), right(m), leaf(m);
  Eigen::MatrixXd threshold(m, 1);
  for (int t = 0; t < num_trees(); ++t) {
    const int root = tree_root(t);
    sizes[t] = tree_root(t + 1) - root;
    for (int i = root; i < tree_root(t + 1); ++i) {
      const Node& nd = at(i);
      feature[i] = nd.feature;
      left[i] = nd.left < 0 ? -1 : nd.left - root;
      right[i] = nd.right < 0 ? -1 : nd.right - root;
      leaf[i] = nd.leaf;
      threshold(i, 0) = nd.threshold;
    }
  }
  detail::ModelWriter w(out, "rf", kModelVersion);
  w.count("classes", num_classes_);
  w.count("features", num_features_);
  w.count("trees", num_trees());
  w.count("nodes", m);
  w.count("leaves", num_leaves());
  w.ints("tree_nodes", sizes);
  w.ints("feature", feature);
  w.ints("left", left);
  w.ints("right", right);
  w.ints("leaf", leaf);
  w.matrix("threshold", threshold);
  w.matrix("probability",
           Eigen::Map<const RowMajorMatrix>(probs_.data(), num_leaves(), num_classes_));
  w.finish();
}

void RandomForest::load(std::istream& in) {
  constexpr int kMax = std::numeric_limits<int>::max();
  detail::ModelReader r(in, "rf", kModelVersion);
  const int c = static_cast<int>(r.count("classes", 1, 1 << 20));
  const int d = static_cast<int>(r.count("features", 1, kMax));
  const int trees = static_cast<int>(r.count("trees", 1, kMax));
  const int m = static_cast<int>(r.count("nodes", trees, kMax));
  const int leaves = static_cast<int>(r.count("leaves", 1, m));
  const Eigen::VectorXi sizes = r.ints("tree_nodes", trees, 1, m);
  const Eigen::VectorXi feature = r.ints("feature", m, -1, d - 1);
  const Eigen::VectorXi left = r.ints("left", m, -1, m - 1);
  const Eigen::VectorXi right = r.ints("right", m, -1, m - 1);
  const Eigen::VectorXi leaf = r.ints("leaf", m, -1, leaves - 1);
  const Eigen::MatrixXd threshold = r.matrix("threshold", m, 1);
  const Eigen::MatrixXd probs = r.matrix("probability", leaves, c);
  r.finish();

  std::vector<int> roots{0};
  for (int t = 0; t < trees; ++t) {
    if (sizes[t] > m - roots.back()) r.fail("tree sizes exceed the node count");
    roots.push_back(roots.back() + sizes[t]);
  }
  if (roots.back() != m) r.fail("tree sizes do not add up to the node count");
  std::vector<Node> nodes(static_cast<std::size_t>(m));
  for (int t = 0; t < trees; ++t) {
    const int root = roots[std::size_t(t)], size = sizes[t];
    for (int i = 0; i < size; ++i) {
      const int g = root + i;
      const std::string where = "tree " + std::to_string(t) + " node " + std::to_string(i);
      Node& nd = nodes[std::size_t(g)];
      nd.feature = feature[g];
      nd.threshold = threshold(g, 0);
      if (nd.feature < 0) {
        if (left[g] != -1 || right[g] != -1 || leaf[g] < 0) r.fail(where + ": malformed leaf");
        nd.leaf = leaf[g];
      } else {
        // Children after their parent: every descent ends at a leaf.
        if (left[g] <= i || left[g] >= size || right[g] <= i || right[g] >= size)
          r.fail(where + ": child index out of range");
        if (leaf[g] != -1) r.fail(where + ": inner node with a leaf index");
        if (!std::isfinite(nd.threshold)) r.fail(where + ": threshold not finite");
        nd.left = root + left[g];
        nd.right = root + right[g];
      }
    }
  }
  for (int l = 0; l < leaves; ++l) {
    const auto row = probs.row(l);
    if (!row.allFinite() || (row.array() < 0.0).any() || std::abs(row.sum() - 1.0) > 1e-9)
      r.fail("leaf " + std::to_string(l) + ": not a probability vector");
  }
  std::vector<double> flat(static_cast<std::size_t>(leaves) * std::size_t(c));
  Eigen::Map<RowMajorMatrix>(flat.data(), leaves, c) = probs;

  nodes_ = std::move(nodes);
  roots_ = std::move(roots);
  probs_ = std::move(flat);
  num_classes_ = c;
  num_features_ = d;
}

std::unique_ptr<Classifier> RandomForest::clone_unfitted() const {
  return std::make_unique<RandomForest>(options_, bootstrap_);
}

}  // namespace isense::har
