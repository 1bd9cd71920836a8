// Random forest: accuracy on separable blobs, hand-checked trees (Gini, midpoints, leaf
// frequencies, min_samples_leaf), determinism, save/load and rejection of corrupt models.
#include "isense/har/random_forest.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "isense/core/error.hpp"
#include "models_synthetic.hpp"

namespace isense::har {
namespace {

ClassifierOptions small_forest(int trees = 40) {
  ClassifierOptions o;
  o.rf_trees = trees;
  return o;
}

// 3 classes in 4-D, centres 3 apart, σ = 0.5.
testing::LabelledSet blobs(int per_class, std::uint64_t seed) {
  Eigen::MatrixXd means(3, 4);
  means << 0, 0, 0, 0,  //
      3, 0, 3, 0,       //
      0, 3, 0, 3;
  return testing::isotropic_blobs(means, per_class, 0.5, seed);
}

std::string saved(const RandomForest& rf) {
  std::ostringstream out;
  rf.save(out);
  return out.str();
}

/// One tree grown on all rows with every feature tried at every node.
RandomForest exact_tree(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int classes,
                        int min_leaf = 1) {
  ClassifierOptions o;
  o.rf_trees = 1;
  o.rf_max_features = static_cast<int>(X.cols());
  o.rf_min_samples_leaf = min_leaf;
  RandomForest rf(o, /*bootstrap=*/false);
  rf.fit(X, y, classes);
  return rf;
}

Eigen::MatrixXd column(std::initializer_list<double> v) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(v.size()), 1);
  Eigen::Index i = 0;
  for (double x : v) m(i++, 0) = x;
  return m;
}

TEST(RandomForest, SeparableBlobsHeldOut) {
  const auto train = blobs(40, 1), test = blobs(100, 2);
  RandomForest rf(small_forest());
  rf.fit(train.X, train.y, 3);
  EXPECT_EQ(rf.name(), "rf");
  EXPECT_EQ(rf.num_classes(), 3);
  EXPECT_EQ(rf.num_features(), 4);
  EXPECT_EQ(rf.num_trees(), 40);
  const double accuracy = (rf.predict(test.X).array() == test.y.array()).cast<double>().mean();
  EXPECT_GE(accuracy, 0.98);
}

TEST(RandomForest, ScoresAreMeanLeafProbabilities) {
  const auto train = blobs(30, 3), test = blobs(20, 4);
  RandomForest rf(small_forest(25));
  rf.fit(train.X, train.y, 4);  // class 3 absent
  const Eigen::MatrixXd s = rf.scores(test.X);
  ASSERT_EQ(s.cols(), 4);
  for (Eigen::Index i = 0; i < s.rows(); ++i) EXPECT_NEAR(s.row(i).sum(), 1.0, 1e-12);
  EXPECT_TRUE((s.array() >= 0.0).all());
  EXPECT_TRUE((s.col(3).array() == 0.0).all());
  // Recompute the mean by walking every tree through the public node accessors.
  for (Eigen::Index i = 0; i < 3; ++i) {
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(4);
    for (int t = 0; t < rf.num_trees(); ++t) {
      int node = rf.tree_root(t);
      while (rf.node_feature(node) >= 0)
        node = test.X(i, rf.node_feature(node)) <= rf.node_threshold(node) ? rf.node_left(node)
                                                                           : rf.node_right(node);
      const Eigen::RowVectorXd p = rf.leaf_probabilities(node);
      EXPECT_NEAR(p.sum(), 1.0, 1e-15);
      sum += p;
    }
    EXPECT_EQ(sum / static_cast<double>(rf.num_trees()), s.row(i));  // same additions
  }
}

// x: 0 0 1 1 2 2, classes 0 0 0 1 1 1. Gini ties the root cuts 0.5 and 1.5 (score 4.5 each);
// the lower η wins. The x = 1 rows cannot be separated: a (½, ½) leaf.
TEST(RandomForest, KnownTreeMidpointsAndLeafFrequencies) {
  const Eigen::MatrixXd X = column({0, 0, 1, 1, 2, 2});
  const Eigen::VectorXi y = (Eigen::VectorXi(6) << 0, 0, 0, 1, 1, 1).finished();
  const RandomForest rf = exact_tree(X, y, 2);
  ASSERT_EQ(rf.num_nodes(), 5);
  EXPECT_EQ(rf.node_feature(0), 0);
  EXPECT_EQ(rf.node_threshold(0), 0.5);
  EXPECT_EQ(rf.leaf_probabilities(rf.node_left(0)), Eigen::RowVector2d(1, 0));
  const int right = rf.node_right(0);
  EXPECT_EQ(rf.node_threshold(right), 1.5);
  EXPECT_EQ(rf.leaf_probabilities(rf.node_left(right)), Eigen::RowVector2d(0.5, 0.5));
  EXPECT_EQ(rf.leaf_probabilities(rf.node_right(right)), Eigen::RowVector2d(0, 1));
  EXPECT_EQ(rf.num_leaves(), 3);
  const double above_half = std::nextafter(0.5, 1.0), above_1_5 = std::nextafter(1.5, 2.0);
  const Eigen::MatrixXd q = column({-5, 0.5, above_half, 1.5, above_1_5, 9});
  const Eigen::MatrixXd s = rf.scores(q);
  Eigen::MatrixXd expected(6, 2);
  expected << 1, 0, 1, 0, 0.5, 0.5, 0.5, 0.5, 0, 1, 0, 1;
  EXPECT_EQ(s, expected);
}

// Gini and entropy disagree: f0 isolates one class-2 row (children (0,0,1) | (4,4,1), Gini
// score 1 + 33/9 ≈ 4.67), f1 puts both class-2 rows left ((1,1,2) | (3,3,0), score 4.5,
// but the lower entropy). The forest must take f0 at η = midpoint(0, 1).
TEST(RandomForest, SplitsByGini) {
  Eigen::MatrixXd X(10, 2);
  Eigen::VectorXi y(10);
  X << 0, 2, 1, 2, 1, 2, 1, 2, 1, 4, 1, 4, 1, 4, 1, 4, 1, 4, 1, 4;
  y << 2, 2, 0, 1, 0, 0, 0, 1, 1, 1;
  const RandomForest rf = exact_tree(X, y, 3);
  EXPECT_EQ(rf.node_feature(0), 0);
  EXPECT_EQ(rf.node_threshold(0), 0.5);
  EXPECT_EQ(rf.leaf_probabilities(rf.node_left(0)), Eigen::RowVector3d(0, 0, 1));
  const int right = rf.node_right(0);
  EXPECT_EQ(rf.node_feature(right), 1);
  EXPECT_EQ(rf.node_threshold(right), 3.0);
}

// With min_samples_leaf = 3 only the cut 3.5 leaves 3 rows a side; children of 3 < 2·3 stop.
TEST(RandomForest, MinSamplesLeaf) {
  const Eigen::MatrixXd X = column({1, 2, 3, 4, 5, 6});
  const Eigen::VectorXi y = (Eigen::VectorXi(6) << 0, 0, 1, 0, 1, 1).finished();
  const RandomForest rf = exact_tree(X, y, 2, 3);
  ASSERT_EQ(rf.num_nodes(), 3);
  EXPECT_EQ(rf.node_threshold(0), 3.5);
  const Eigen::RowVectorXd left = rf.leaf_probabilities(rf.node_left(0));
  const Eigen::RowVectorXd right = rf.leaf_probabilities(rf.node_right(0));
  EXPECT_DOUBLE_EQ(left[0], 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(right[1], 2.0 / 3.0);
  EXPECT_EQ(exact_tree(X.topRows(5), y.head(5), 2, 3).num_nodes(), 1);  // 5 < 2·3 rows
}

TEST(RandomForest, ConstantFeaturesGiveOneLeaf) {
  const Eigen::MatrixXd X = Eigen::MatrixXd::Constant(4, 3, 7.0);
  const Eigen::VectorXi y = (Eigen::VectorXi(4) << 0, 1, 1, 1).finished();
  const RandomForest rf = exact_tree(X, y, 2);
  ASSERT_EQ(rf.num_nodes(), 1);
  EXPECT_EQ(rf.leaf_probabilities(0), Eigen::RowVector2d(0.25, 0.75));
}

TEST(RandomForest, DeterministicAcrossThreadCountsAndSeeded) {
  const auto train = blobs(50, 5), test = blobs(30, 6);
  ClassifierOptions one = small_forest(30), two = one, other = one;
  one.threads = 1;
  two.threads = 2;
  other.seed = 2;
  RandomForest a(one), b(two), c(other);
  a.fit(train.X, train.y, 3);
  b.fit(train.X, train.y, 3);
  c.fit(train.X, train.y, 3);
  EXPECT_EQ(a.scores(test.X), b.scores(test.X));
  EXPECT_EQ(saved(a), saved(b));
  EXPECT_NE(saved(a), saved(c));
}

TEST(RandomForest, ManyRowsUseWideIndices) {
  // Above 65,535 rows the presorted tables switch to 32-bit entries.
  const Eigen::Index n = 70000;
  Eigen::MatrixXd X(n, 2);
  Eigen::VectorXi y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    X(i, 0) = static_cast<double>(i % 1000);
    X(i, 1) = static_cast<double>((i * 7919) % 613);
    y[i] = X(i, 0) < 400 ? 0 : 1;
  }
  ClassifierOptions o = small_forest(2);
  o.rf_max_features = 2;
  o.threads = 2;
  RandomForest rf(o);
  rf.fit(X, y, 2);
  EXPECT_EQ(rf.predict(X), y);
  EXPECT_EQ(rf.node_feature(0), 0);
  EXPECT_EQ(rf.node_threshold(0), 399.5);
}

TEST(RandomForest, SaveLoadRoundTripIsExact) {
  const auto train = blobs(30, 7), test = blobs(20, 8);
  RandomForest rf(small_forest(10));
  rf.fit(train.X, train.y, 3);
  const std::string text = saved(rf);
  RandomForest loaded;
  std::istringstream in(text + "trailing");
  loaded.load(in);
  EXPECT_EQ(loaded.scores(test.X), rf.scores(test.X));
  EXPECT_EQ(loaded.num_nodes(), rf.num_nodes());
  EXPECT_EQ(saved(loaded), text);
  std::string rest;
  in >> rest;
  EXPECT_EQ(rest, "trailing");
  const auto fresh = rf.clone_unfitted();
  EXPECT_EQ(fresh->num_features(), 0);
}

/// The saved model with the line after the one starting with `header` replaced.
std::string with_line_after(const std::string& text, const std::string& header,
                            const std::string& line) {
  const auto h = text.find("\n" + header);
  EXPECT_NE(h, std::string::npos) << header;
  const auto begin = text.find('\n', h + 1) + 1;
  const auto end = text.find('\n', begin);
  return text.substr(0, begin) + line + text.substr(end);
}

TEST(RandomForest, CorruptStreamsAreRejected) {
  const Eigen::MatrixXd X = column({0, 0, 1, 1, 2, 2});
  const Eigen::VectorXi y = (Eigen::VectorXi(6) << 0, 0, 0, 1, 1, 1).finished();
  const std::string text = saved(exact_tree(X, y, 2));
  auto rejected = [](const std::string& s) {
    std::istringstream in(s);
    RandomForest rf;
    try {
      rf.load(in);
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.field(), "rf");
      EXPECT_EQ(rf.num_features(), 0);  // nothing half-loaded
      return true;
    }
    return false;
  };
  for (std::size_t len = 0; len + 1 < text.size(); ++len)
    EXPECT_TRUE(rejected(text.substr(0, len))) << "prefix of " << len;
  // Nodes are feature 0, leaf, feature 0, leaf, leaf; children 1 2 / 3 4 (tree-local).
  EXPECT_TRUE(rejected(with_line_after(text, "ints left", "0 -1 3 -1 -1")));   // cycle
  EXPECT_TRUE(rejected(with_line_after(text, "ints right", "2 -1 5 -1 -1")));  // past the tree
  EXPECT_TRUE(rejected(with_line_after(text, "ints feature", "1 -1 0 -1 -1")));  // D = 1
  EXPECT_TRUE(rejected(with_line_after(text, "ints leaf", "-1 0 -1 1 -1")));   // leaf without
  EXPECT_TRUE(rejected(with_line_after(text, "ints tree_nodes", "4")));        // sizes ≠ nodes
  EXPECT_TRUE(rejected(with_line_after(text, "matrix probability", "0.5 0.6")));
  EXPECT_TRUE(rejected(with_line_after(text, "matrix probability", "-0.5 1.5")));
  EXPECT_TRUE(rejected(with_line_after(text, "matrix threshold", "nan")));
  std::string foreign = text;
  foreign.replace(0, 2, "rba");
  EXPECT_TRUE(rejected(foreign));
  EXPECT_FALSE(rejected(text));
}

TEST(RandomForest, InputChecks) {
  const auto train = blobs(10, 9);
  RandomForest rf(small_forest(3));
  EXPECT_THROW(rf.scores(train.X), std::logic_error);
  std::ostringstream out;
  EXPECT_THROW(rf.save(out), std::logic_error);
  EXPECT_THROW(rf.fit(train.X, train.y, 2), std::invalid_argument);  // label 2 ≥ 2
  rf.fit(train.X, train.y, 3);
  EXPECT_THROW(rf.scores(Eigen::MatrixXd::Zero(2, 5)), std::invalid_argument);
  Eigen::MatrixXd nan = train.X.topRows(2);
  nan(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(rf.predict(nan), std::invalid_argument);
  EXPECT_EQ(rf.scores(Eigen::MatrixXd(0, 4)).rows(), 0);
  ClassifierOptions bad;
  bad.rf_trees = 0;
  EXPECT_THROW(RandomForest{bad}, std::invalid_argument);
  ClassifierOptions wide = small_forest(3);
  wide.rf_max_features = 100;  // clamped to D
  RandomForest w(wide);
  w.fit(train.X, train.y, 3);
  EXPECT_EQ(w.predict(train.X), train.y);
}

}  // namespace
}  // namespace isense::har
