// Sequential feature selection (thesis Sec. 4.4.1.2): a crafted criterion with known plain
// and floating answers, informative features found by a classifier, evaluators, options.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "isense/core/error.hpp"
#include "isense/har/feature_selection.hpp"
#include "isense/har/lsm.hpp"

namespace isense::har {
namespace {

/// A criterion on subsets of {0,1,2,3} where greedy forward search is misled by feature 0:
/// best single {0}, best pair {1,2}, best triple {1,2,3}.
double crafted(const std::vector<int>& f) {
  std::vector<int> s = f;
  std::sort(s.begin(), s.end());
  static const std::map<std::vector<int>, double> j = {
      {{0}, .5}, {{1}, .4}, {{2}, .4}, {{3}, .3},
      {{0, 1}, .6}, {{0, 2}, .6}, {{0, 3}, .55}, {{1, 2}, .8}, {{1, 3}, .5}, {{2, 3}, .5},
      {{0, 1, 2}, .85}, {{0, 1, 3}, .7}, {{0, 2, 3}, .7}, {{1, 2, 3}, .95},
      {{0, 1, 2, 3}, .9}};
  return j.at(s);
}

SelectionOptions opts(SelectionDirection dir, bool floating, int target) {
  SelectionOptions o;
  o.direction = dir;
  o.floating = floating;
  o.target_size = target;
  return o;
}

TEST(FeatureSelection, PlainForwardIsGreedy) {
  const auto r = select_features(4, crafted, opts(SelectionDirection::kForward, false, 3));
  EXPECT_EQ(r.selected, (std::vector<int>{0, 1, 2}));  // tie {0,1} = {0,2}: lower index
  EXPECT_DOUBLE_EQ(r.accuracy, .85);
  ASSERT_EQ(r.steps.size(), 3u);
  const double acc[] = {.5, .6, .85};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r.steps[i].feature, r.selected[i]);
    EXPECT_TRUE(r.steps[i].added);
    EXPECT_EQ(r.steps[i].size, static_cast<int>(i) + 1);
    EXPECT_DOUBLE_EQ(r.steps[i].accuracy, acc[i]);
  }
  EXPECT_EQ(r.evaluations, 4 + 3 + 2);
  EXPECT_EQ(r.termination, SelectionTermination::kTargetSize);
}

TEST(FeatureSelection, FloatingForwardUndoesTheMisleadingFirstChoice) {
  const auto r = select_features(4, crafted, opts(SelectionDirection::kForward, true, 3));
  EXPECT_EQ(r.selected, (std::vector<int>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(r.accuracy, .95);
  // +0, +1, +2, −0 (beats the best pair {0,1}), +3; no exclusion beats {1,2} afterwards.
  ASSERT_EQ(r.steps.size(), 5u);
  EXPECT_FALSE(r.steps[3].added);
  EXPECT_EQ(r.steps[3].feature, 0);
  EXPECT_EQ(r.steps[4].feature, 3);
  EXPECT_EQ(r.evaluations, 4 + 3 + 2 + 2 + 2 + 2);
  EXPECT_DOUBLE_EQ(r.best_accuracy[2], .8);
  EXPECT_EQ(r.best_subset[2], (std::vector<int>{1, 2}));
}

TEST(FeatureSelection, PlainBackwardRemovesTheLeastUseful) {
  const auto r = select_features(4, crafted, opts(SelectionDirection::kBackward, false, 2));
  EXPECT_EQ(r.selected, (std::vector<int>{1, 2}));
  EXPECT_DOUBLE_EQ(r.accuracy, .8);
  ASSERT_EQ(r.steps.size(), 2u);
  EXPECT_EQ(r.steps[0].feature, 0);
  EXPECT_EQ(r.steps[1].feature, 3);
  EXPECT_DOUBLE_EQ(r.best_accuracy[4], .9);
  EXPECT_EQ(r.evaluations, 1 + 4 + 3);
}

TEST(FeatureSelection, FloatingBackwardAndTargetEqualToAll) {
  const auto r = select_features(4, crafted, opts(SelectionDirection::kBackward, true, 2));
  EXPECT_EQ(r.selected, (std::vector<int>{1, 2}));
  const auto all = select_features(4, crafted, opts(SelectionDirection::kBackward, false, 4));
  EXPECT_EQ(all.selected, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(all.steps.empty());
}

/// 4 classes from the signs of features 3 and 11; the other 18 are noise.
struct Informative {
  Eigen::MatrixXd X;
  Eigen::VectorXi y;
};
Informative informative(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Informative d{Eigen::MatrixXd(n, 20), Eigen::VectorXi(n)};
  for (int i = 0; i < n; ++i) {
    const int c = i % 4;
    for (int j = 0; j < 20; ++j) d.X(i, j) = g(rng);
    d.X(i, 3) = (c & 1 ? 2.0 : -2.0) + 0.5 * g(rng);
    d.X(i, 11) = (c & 2 ? 2.0 : -2.0) + 0.5 * g(rng);
    d.y[i] = c;
  }
  return d;
}

class Informative2of20 : public ::testing::TestWithParam<std::tuple<SelectionDirection, bool>> {};

TEST_P(Informative2of20, FindsTheTwoInformativeFeatures) {
  const auto d = informative(400, 31);
  ClassifierOptions co;
  co.threads = 1;
  const Lsm lsm(co);
  auto o = opts(std::get<0>(GetParam()), std::get<1>(GetParam()), 2);
  const auto r = select_features(d.X, d.y, 4, lsm, o);
  std::vector<int> s = r.selected;
  std::sort(s.begin(), s.end());
  EXPECT_EQ(s, (std::vector<int>{3, 11}));
  EXPECT_GT(r.accuracy, 0.98);
  // Independent of the number of threads.
  o.threads = 1;
  const auto r1 = select_features(d.X, d.y, 4, lsm, o);
  EXPECT_EQ(r1.selected, r.selected);
  EXPECT_EQ(r1.accuracy, r.accuracy);
}

INSTANTIATE_TEST_SUITE_P(Variants, Informative2of20,
                         ::testing::Combine(::testing::Values(SelectionDirection::kForward,
                                                              SelectionDirection::kBackward),
                                            ::testing::Bool()));

TEST(FeatureSelection, ForwardSingleInformativeFeatureScoresHalf) {
  const auto d = informative(400, 32);
  const Lsm lsm;
  const auto r = select_features(d.X, d.y, 4, lsm, opts(SelectionDirection::kForward, false, 1));
  ASSERT_EQ(r.selected.size(), 1u);
  EXPECT_TRUE(r.selected[0] == 3 || r.selected[0] == 11);
  EXPECT_NEAR(r.accuracy, 0.5, 0.05);  // one sign bit of two
}

TEST(FeatureSelection, EvaluatorsScoreSubsets) {
  const auto d = informative(200, 33);
  const auto test = informative(200, 34);
  const Lsm lsm;
  const auto cv = cross_validation_evaluator(d.X, d.y, 4, lsm, 5, 1);
  EXPECT_GT(cv({3, 11}), 0.97);
  EXPECT_LT(cv({0, 1}), 0.45);
  EXPECT_EQ(cv({11, 3}), cv({3, 11}));
  EXPECT_THROW(cv({}), std::invalid_argument);
  EXPECT_THROW(cv({20}), std::invalid_argument);
  const auto hold = holdout_evaluator(d.X, d.y, test.X, test.y, 4, lsm);
  EXPECT_GT(hold({3, 11}), 0.97);
  EXPECT_THROW(cross_validation_evaluator(d.X, d.y, 4, lsm, 1, 1), core::OptionError);
}

TEST(FeatureSelection, OptionsAreValidatedNamingTheField) {
  auto check = [](const SelectionOptions& o, int d, const std::string& field) {
    try {
      select_features(d, crafted, o);
      FAIL() << field;
    } catch (const core::OptionError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(field + ":", 0), 0u) << e.what();
    }
  };
  SelectionOptions o;
  o.target_size = 0;
  check(o, 4, "target_size");
  o.target_size = 5;
  check(o, 4, "target_size");
  o.target_size = 2;
  o.folds = 1;
  check(o, 4, "folds");
}

TEST(FeatureSelection, EvaluatorExceptionsPropagate) {
  const SubsetEvaluator bad = [](const std::vector<int>& f) -> double {
    if (f.size() > 1) throw std::runtime_error("boom");
    return 0.5;
  };
  EXPECT_THROW(select_features(5, bad, opts(SelectionDirection::kForward, false, 3)), std::runtime_error);
}

}  // namespace
}  // namespace isense::har
