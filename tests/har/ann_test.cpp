// The ANN of thesis Sec. 4.4.2.7: learning known problems, the "unclassified" rule, the
// seed, back-propagation against a naive implementation, save/load.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "learn_test_util.hpp"
#include "isense/core/error.hpp"
#include "isense/har/ann.hpp"

namespace isense::har {
namespace {

using testing::blobs;
using testing::saved;

constexpr double kExact = 1e-12;  // same arithmetic, different evaluation order

double accuracy(const Eigen::VectorXi& p, const Eigen::VectorXi& y) {
  return static_cast<double>((p.array() == y.array()).count()) / static_cast<double>(y.size());
}

TEST(Ann, LearnsThreeBlobsAndStopsAtTheTargetError) {
  const auto train = blobs(3, 40, 4, 3.0, 0.5, 21);
  const auto test = blobs(3, 30, 4, 3.0, 0.5, 22);
  Ann ann;
  ann.fit(train.X, train.y, 3);
  const auto& s = ann.training_summary();
  EXPECT_EQ(s.termination, AnnTermination::kTargetError);
  EXPECT_LE(s.final_error, 0.03);
  EXPECT_LT(s.epochs, 5000);
  ASSERT_EQ(s.epoch_error.size(), static_cast<std::size_t>(s.epochs));
  EXPECT_EQ(s.epoch_error.back(), s.final_error);
  EXPECT_GT(s.epoch_error.front(), s.final_error);
  EXPECT_GE(accuracy(ann.predict(test.X), test.y), 0.95);
  const Eigen::MatrixXd o = ann.scores(test.X);
  EXPECT_TRUE((o.array() > 0).all() && (o.array() < 1).all());
  EXPECT_EQ(o.cols(), 3);
}

TEST(Ann, LearnsXor) {
  Eigen::MatrixXd X(40, 2);
  Eigen::VectorXi y(40);
  for (int i = 0; i < 40; ++i) {
    const int a = i % 2, b = (i / 2) % 2;
    X.row(i) << a, b;
    y[i] = a ^ b;
  }
  Ann ann;
  ann.fit(X, y, 2);
  EXPECT_EQ(ann.training_summary().termination, AnnTermination::kTargetError);
  EXPECT_EQ(ann.predict(X), y);
}

TEST(Ann, TargetErrorIsHalfTheSquaredDistanceToTheOneHotTarget) {
  const Eigen::RowVector3d o(0.8, 0.3, 0.1);
  EXPECT_NEAR(Ann::target_error(o, 0), 0.5 * (0.04 + 0.09 + 0.01), kExact);
  EXPECT_NEAR(Ann::target_error(o, 2), 0.5 * (0.64 + 0.09 + 0.81), kExact);
}

TEST(Ann, UnclassifiedRuleOnCraftedOutputs) {
  const double t = 0.25;
  EXPECT_EQ(Ann::classify_output(Eigen::RowVector3d(0.9, 0.1, 0.05), t), 0);
  EXPECT_EQ(Ann::classify_output(Eigen::RowVector3d(0.1, 0.2, 0.6), t), 2);
  // ½(0.5² + 0.45² + 0.1²) = 0.23125 < 0.25: classified although far from one-hot.
  EXPECT_EQ(Ann::classify_output(Eigen::RowVector3d(0.5, 0.45, 0.1), t), 0);
  // ½(0.5² + 0.5²) = 0.25 is not below the threshold.
  EXPECT_EQ(Ann::classify_output(Eigen::RowVector3d(0.5, 0.5, 0.0), t), -1);
  // Weak winner: ½(0.7² + 0.2² + 0.1²) = 0.27.
  EXPECT_EQ(Ann::classify_output(Eigen::RowVector3d(0.3, 0.2, 0.1), t), -1);
  // Two strong outputs: ½(0.1² + 0.85²) = 0.366.
  EXPECT_EQ(Ann::classify_output(Eigen::RowVector3d(0.9, 0.85, 0.0), t), -1);
  EXPECT_EQ(Ann::classify_output(Eigen::RowVector3d(0.9, 0.85, 0.0), 0.5), 0);
}

// For thresholds ≤ 0.25, "predict(x) == y" is exactly the thesis's "error against the
// desired output of y is below the threshold".
TEST(Ann, RuleEqualsTheThesisCriterionForEveryTrueClass) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 20000; ++trial) {
    Eigen::RowVectorXd o(4);
    for (int k = 0; k < 4; ++k) o[k] = std::pow(u(rng), 3.0 - 2.5 * (k == trial % 4));
    for (const double t : {0.25, 0.1}) {
      const int p = Ann::classify_output(o, t);
      for (int y = 0; y < 4; ++y) EXPECT_EQ(p == y, Ann::target_error(o, y) < t) << o << " y=" << y;
    }
  }
}

TEST(Ann, PredictAppliesTheRuleWithTheOptionsThreshold) {
  const auto train = blobs(3, 30, 3, 0.2, 1.0, 23);  // overlapping: some outputs are weak
  ClassifierOptions o;
  o.ann_max_epochs = 20;
  Ann ann(o);
  ann.fit(train.X, train.y, 3);
  const Eigen::MatrixXd s = ann.scores(train.X);
  const Eigen::VectorXi p = ann.predict(train.X);
  int unclassified = 0;
  for (Eigen::Index i = 0; i < s.rows(); ++i) {
    EXPECT_EQ(p[i], Ann::classify_output(s.row(i), 0.25));
    unclassified += p[i] == -1;
  }
  EXPECT_GT(unclassified, 0);
  EXPECT_EQ(ann.Classifier::predict(train.X).minCoeff(), 0);  // plain arg max never refuses
}

TEST(Ann, SameSeedSameNetworkOtherSeedOtherNetwork) {
  const auto train = blobs(3, 20, 3, 2.0, 0.7, 24);
  ClassifierOptions o;
  o.ann_max_epochs = 50;
  Ann a(o), b(o);
  a.fit(train.X, train.y, 3);
  b.fit(train.X, train.y, 3);
  EXPECT_EQ(saved(a), saved(b));
  EXPECT_EQ(a.training_summary().epoch_error, b.training_summary().epoch_error);
  o.seed = 2;
  Ann c(o);
  c.fit(train.X, train.y, 3);
  EXPECT_NE(saved(a), saved(c));
}

TEST(Ann, StopsAtMaxEpochsAndReportsIt) {
  const auto train = blobs(3, 20, 3, 0.5, 1.0, 25);
  ClassifierOptions o;
  o.ann_max_epochs = 7;
  Ann ann(o);
  ann.fit(train.X, train.y, 3);
  EXPECT_EQ(ann.training_summary().epochs, 7);
  EXPECT_EQ(ann.training_summary().termination, AnnTermination::kMaxEpochs);
  EXPECT_STREQ(to_string(ann.training_summary().termination), "max_epochs");
  EXPECT_EQ(ann.training_summary().epoch_error.size(), 7u);
}

// One pattern (so the shuffle is the identity): the network after a few epochs equals a
// plain Eigen transcription of back-propagation from the documented initial weights
// (U[0, init_max) from mt19937_64(seed), hidden then output layer, row-major, bias last).
TEST(Ann, MatchesNaiveBackPropagationOnOnePattern) {
  const int d = 3, h = 4, c = 2, epochs = 5;
  ClassifierOptions o;
  o.ann_hidden = h;
  o.ann_max_epochs = epochs;
  o.ann_target_error = 0.0;
  o.seed = 77;
  const Eigen::RowVector3d x(0.3, -1.2, 0.8);
  Ann ann(o);
  ann.fit(x, Eigen::VectorXi::Constant(1, 1), c);

  std::mt19937_64 rng(o.seed);
  auto uniform = [&] { return o.ann_init_max * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  Eigen::MatrixXd W1(h, d + 1), W2(c, h + 1);
  for (int i = 0; i < h; ++i)
    for (int j = 0; j <= d; ++j) W1(i, j) = uniform();
  for (int i = 0; i < c; ++i)
    for (int j = 0; j <= h; ++j) W2(i, j) = uniform();
  auto g = [](const Eigen::VectorXd& a) { return (1.0 + (-a.array()).exp()).inverse().matrix().eval(); };
  const Eigen::Vector4d xb(x[0], x[1], x[2], 1.0);
  const Eigen::Vector2d t(0.0, 1.0);
  Eigen::VectorXd out;
  for (int e = 0; e < epochs; ++e) {
    const Eigen::VectorXd hid = g(W1 * xb);
    Eigen::VectorXd hb(h + 1);
    hb << hid, 1.0;
    out = g(W2 * hb);
    const Eigen::VectorXd d_out = (t - out).cwiseProduct(out).cwiseProduct(Eigen::VectorXd::Ones(c) - out);
    const Eigen::VectorXd d_hid = (W2.leftCols(h).transpose() * d_out).cwiseProduct(hid).cwiseProduct(Eigen::VectorXd::Ones(h) - hid);
    EXPECT_NEAR(ann.training_summary().epoch_error[static_cast<std::size_t>(e)], 0.5 * (t - out).squaredNorm(), kExact);
    W2 += o.ann_learning_rate * d_out * hb.transpose();
    W1 += o.ann_learning_rate * d_hid * xb.transpose();
  }
  Eigen::VectorXd hb(h + 1);
  hb << g(W1 * xb), 1.0;
  const Eigen::VectorXd expected = g(W2 * hb);
  const Eigen::MatrixXd got = ann.scores(x);
  EXPECT_NEAR(got(0, 0), expected[0], kExact);
  EXPECT_NEAR(got(0, 1), expected[1], kExact);
}

TEST(Ann, SaveLoadIsExact) {
  const auto train = blobs(3, 20, 5, 2.0, 0.7, 26);
  ClassifierOptions o;
  o.ann_max_epochs = 100;
  Ann ann(o);
  ann.fit(train.X, train.y, 3);
  const std::string text = saved(ann);
  Ann loaded;
  std::istringstream in(text);
  loaded.load(in);
  EXPECT_TRUE(loaded.scores(train.X).cwiseEqual(ann.scores(train.X)).all());
  EXPECT_EQ(loaded.training_summary().termination, AnnTermination::kNotTrained);
  for (std::size_t cut = 0; cut < text.size(); cut += text.size() / 13 + 1) {
    std::istringstream part(text.substr(0, cut));
    EXPECT_THROW(Ann().load(part), core::InputError) << cut;
  }
  std::string bad = text;
  bad.replace(bad.find("inputs 5"), 8, "inputs 6");
  std::istringstream wrong(bad);
  EXPECT_THROW(Ann().load(wrong), core::InputError);
}

TEST(Ann, BadInputThrows) {
  Ann ann;
  EXPECT_THROW(ann.scores(Eigen::MatrixXd::Zero(1, 2)), std::logic_error);
  EXPECT_THROW(ann.fit(Eigen::MatrixXd::Zero(3, 2), Eigen::VectorXi::Zero(2), 2), std::invalid_argument);
  EXPECT_THROW(ann.fit(Eigen::MatrixXd::Zero(0, 2), Eigen::VectorXi::Zero(0), 2), std::invalid_argument);
  EXPECT_THROW(ann.fit(Eigen::MatrixXd::Zero(2, 2), Eigen::VectorXi::Constant(2, 3), 2), std::invalid_argument);
  ClassifierOptions o;
  o.ann_max_epochs = 1;
  Ann small(o);
  small.fit(Eigen::MatrixXd::Zero(2, 2), Eigen::VectorXi::Zero(2), 2);
  EXPECT_THROW(small.scores(Eigen::MatrixXd::Zero(1, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace isense::har
