// The Classifier interface: options validation, the factory, the default predict, and
// save/load of every classifier the factory makes.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

#include "learn_test_util.hpp"
#include "isense/core/error.hpp"
#include "isense/har/classifier.hpp"

namespace isense::har {
namespace {

using testing::blobs;
using testing::saved;

struct BadOption {
  const char* field;
  std::function<void(ClassifierOptions&)> set;
};

class ValidateTest : public ::testing::TestWithParam<BadOption> {};

TEST_P(ValidateTest, RejectsNamingTheField) {
  ClassifierOptions o;
  GetParam().set(o);
  try {
    o.Validate();
    FAIL() << "accepted a bad " << GetParam().field;
  } catch (const core::OptionError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(std::string(GetParam().field) + ":", 0), 0u) << e.what();
  }
  EXPECT_THROW(make_classifier("lsm", o), core::OptionError);
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();

INSTANTIATE_TEST_SUITE_P(
    Fields, ValidateTest,
    ::testing::Values(
        BadOption{"knn_k", [](ClassifierOptions& o) { o.knn_k = 0; }},
        BadOption{"svm_gamma", [](ClassifierOptions& o) { o.svm_gamma = -4.0; }},
        BadOption{"svm_gamma", [](ClassifierOptions& o) { o.svm_gamma = kNaN; }},
        BadOption{"svm_c", [](ClassifierOptions& o) { o.svm_c = 0.0; }},
        BadOption{"ann_hidden", [](ClassifierOptions& o) { o.ann_hidden = 0; }},
        BadOption{"ann_learning_rate", [](ClassifierOptions& o) { o.ann_learning_rate = 0.0; }},
        BadOption{"ann_init_max", [](ClassifierOptions& o) { o.ann_init_max = -0.2; }},
        BadOption{"ann_target_error", [](ClassifierOptions& o) { o.ann_target_error = -1.0; }},
        BadOption{"ann_max_epochs", [](ClassifierOptions& o) { o.ann_max_epochs = 0; }},
        BadOption{"ann_unclassified", [](ClassifierOptions& o) { o.ann_unclassified = 0.0; }},
        BadOption{"bdm_ridge", [](ClassifierOptions& o) { o.bdm_ridge = -1e-6; }},
        BadOption{"dtw_window", [](ClassifierOptions& o) { o.dtw_window = -2; }}));

TEST(ClassifierOptions, DefaultsAreTheThesisValuesAndValid) {
  const ClassifierOptions o;
  EXPECT_NO_THROW(o.Validate());
  EXPECT_EQ(o.knn_k, 7);
  EXPECT_EQ(o.svm_gamma, 4.0);
  EXPECT_FALSE(o.svm_one_vs_one);
  EXPECT_EQ(o.ann_hidden, 12);
  EXPECT_EQ(o.ann_learning_rate, 0.2);
  EXPECT_EQ(o.ann_target_error, 0.03);
  EXPECT_EQ(o.ann_max_epochs, 5000);
  EXPECT_EQ(o.ann_unclassified, 0.25);
}

TEST(Factory, EveryNameConstructsItsClassifier) {
  const auto names = classifier_names();
  EXPECT_EQ(names.size(), 12u);
  for (const auto& n : names) {
    const auto c = make_classifier(n);
    ASSERT_NE(c, nullptr) << n;
    EXPECT_EQ(c->name(), n);
    EXPECT_EQ(c->clone_unfitted()->name(), n);
  }
}

TEST(Factory, UnknownNameThrowsListingTheKnownOnes) {
  try {
    make_classifier("perceptron");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("perceptron"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("svm"), std::string::npos);
  }
  EXPECT_THROW(make_classifier(""), std::invalid_argument);
  EXPECT_THROW(make_classifier("SVM"), std::invalid_argument);
}

/// A classifier whose scores are fixed, to test the default predict.
class FixedScores final : public Classifier {
 public:
  explicit FixedScores(Eigen::MatrixXd s) : s_(std::move(s)) {}
  std::string name() const override { return "fixed"; }
  void fit(const Eigen::MatrixXd&, const Eigen::VectorXi&, int) override {}
  Eigen::MatrixXd scores(const Eigen::MatrixXd&) const override { return s_; }
  void save(std::ostream&) const override {}
  void load(std::istream&) override {}
  std::unique_ptr<Classifier> clone_unfitted() const override { return std::make_unique<FixedScores>(s_); }
  int num_classes() const override { return static_cast<int>(s_.cols()); }
  int num_features() const override { return 1; }

 private:
  Eigen::MatrixXd s_;
};

TEST(DefaultPredict, ArgMaxFirstOnTiesNaNNeverWins) {
  Eigen::MatrixXd s(5, 3);
  s << 0.1, 0.7, 0.2,   // plain arg max
      -1, -3, -2,       // negative scores
      0.5, 0.5, 0.1,    // tie: first
      kNaN, 0.2, 0.3,   // NaN skipped
      kNaN, kNaN, kNaN;  // nothing to choose
  const Eigen::VectorXi p = FixedScores(s).predict(Eigen::MatrixXd(5, 1));
  EXPECT_EQ(p, (Eigen::VectorXi(5) << 1, 0, 0, 2, -1).finished());
}

class EveryClassifier : public ::testing::TestWithParam<std::string> {};

// Every classifier reproduces its predictions exactly after save/load, and a truncated or
// garbled stream is an InputError.
TEST_P(EveryClassifier, SaveLoadRoundTripAndTruncation) {
  ClassifierOptions o;
  o.ann_max_epochs = 300;
  const auto train = blobs(3, 20, 4, 3.0, 0.5, 11);
  const auto test = blobs(3, 10, 4, 3.0, 0.5, 12);
  auto c = make_classifier(GetParam(), o);
  c->fit(train.X, train.y, 3);
  EXPECT_EQ(c->num_classes(), 3);
  EXPECT_EQ(c->num_features(), 4);
  const std::string text = saved(*c);
  auto d = make_classifier(GetParam(), o);
  std::istringstream in(text);
  d->load(in);
  EXPECT_EQ(d->predict(test.X), c->predict(test.X));
  const Eigen::MatrixXd sc = c->scores(test.X), sd = d->scores(test.X);
  EXPECT_TRUE(sc.cwiseEqual(sd).all() || (sc.array().isNaN() == sd.array().isNaN()).all());
  EXPECT_EQ(saved(*d), text);
  for (const double frac : {0.0, 0.1, 0.5, 0.9}) {
    std::istringstream cut(text.substr(0, static_cast<std::size_t>(frac * static_cast<double>(text.size()))));
    EXPECT_THROW(make_classifier(GetParam(), o)->load(cut), core::InputError) << frac;
  }
  std::istringstream garbled("x" + text);
  EXPECT_THROW(make_classifier(GetParam(), o)->load(garbled), core::InputError);
}

INSTANTIATE_TEST_SUITE_P(Factory, EveryClassifier, ::testing::ValuesIn(classifier_names()));

}  // namespace
}  // namespace isense::har
