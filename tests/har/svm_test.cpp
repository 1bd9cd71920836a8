// SVM through LIBSVM (thesis Sec. 4.4.2.6): known answers on separable data, decision values
// against LIBSVM called directly, one-vs-one, save/load, bad input.
#include <gtest/gtest.h>
#include <libsvm/svm.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>
#include <vector>

#include "learn_test_util.hpp"
#include "isense/core/error.hpp"
#include "isense/har/svm.hpp"

namespace isense::har {
namespace {

using testing::blobs;
using testing::saved;

double accuracy(const Eigen::VectorXi& p, const Eigen::VectorXi& y) {
  return static_cast<double>((p.array() == y.array()).count()) / static_cast<double>(y.size());
}

ClassifierOptions svm_options(bool ovo, double gamma = 0.5) {
  ClassifierOptions o;
  o.svm_one_vs_one = ovo;
  o.svm_gamma = gamma;
  return o;
}

class SvmModes : public ::testing::TestWithParam<bool> {};

TEST_P(SvmModes, SeparableBlobsAreClassifiedPerfectly) {
  const auto train = blobs(4, 30, 3, 4.0, 0.4, 1);
  const auto test = blobs(4, 25, 3, 4.0, 0.4, 2);
  Svm svm(svm_options(GetParam()));
  svm.fit(train.X, train.y, 4);
  EXPECT_EQ(svm.one_vs_one(), GetParam());
  EXPECT_EQ(accuracy(svm.predict(train.X), train.y), 1.0);
  EXPECT_EQ(accuracy(svm.predict(test.X), test.y), 1.0);
  // The arg max of the scores agrees with predict on clear-cut data, in both modes.
  EXPECT_EQ(svm.Classifier::predict(test.X), svm.predict(test.X));
  const auto& s = svm.training_summary();
  EXPECT_EQ(s.support_vectors.size(), GetParam() ? 1u : 4u);
  for (const int n : s.support_vectors) EXPECT_GT(n, 0);
}

TEST_P(SvmModes, LinearlySeparableTwoClassesWithThesisGamma) {
  // Two classes split by the plane x0 + x1 = 0, margin 0.2, features in [−1, 1] (ζ = 4).
  Eigen::MatrixXd X(80, 2);
  Eigen::VectorXi y(80);
  for (int i = 0; i < 80; ++i) {
    const double t = -1.0 + 2.0 * (i / 2) / 39.0, side = i % 2 ? 1.0 : -1.0;
    X.row(i) << t, -t + side * (0.2 + 0.5 * std::abs(std::sin(3.0 * i)));
    y[i] = i % 2;
  }
  Svm svm(svm_options(GetParam(), 4.0));
  svm.fit(X, y, 2);
  EXPECT_EQ(accuracy(svm.predict(X), y), 1.0);
}

TEST_P(SvmModes, ThreadCountDoesNotChangeTheModel) {
  const auto train = blobs(3, 40, 5, 1.5, 1.0, 3);
  auto o1 = svm_options(GetParam()), o2 = o1;
  o1.threads = 1;
  o2.threads = 2;
  Svm a(o1), b(o2);
  a.fit(train.X, train.y, 3);
  b.fit(train.X, train.y, 3);
  EXPECT_EQ(saved(a), saved(b));
  EXPECT_TRUE(a.scores(train.X).cwiseEqual(b.scores(train.X)).all());
}

TEST_P(SvmModes, SaveLoadIsExactAndKeepsTheMode) {
  const auto train = blobs(3, 30, 4, 1.5, 1.0, 4);
  const auto test = blobs(3, 20, 4, 1.5, 1.0, 5);
  Svm svm(svm_options(GetParam()));
  svm.fit(train.X, train.y, 3);
  const std::string text = saved(svm);
  Svm loaded(svm_options(!GetParam()));  // the stream's mode wins over the options
  std::istringstream in(text);
  loaded.load(in);
  EXPECT_EQ(loaded.one_vs_one(), GetParam());
  EXPECT_TRUE(loaded.scores(test.X).cwiseEqual(svm.scores(test.X)).all());
  EXPECT_EQ(loaded.predict(test.X), svm.predict(test.X));
  EXPECT_EQ(saved(loaded), text);
  for (std::size_t cut = 0; cut < text.size(); cut += text.size() / 17 + 1) {
    std::istringstream part(text.substr(0, cut));
    EXPECT_THROW(Svm().load(part), core::InputError) << cut;
  }
}

INSTANTIATE_TEST_SUITE_P(OvrAndOvo, SvmModes, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "OneVsOne" : "OneVsRest"; });

/// LIBSVM trained directly on the same problem, for comparison.
struct DirectLibsvm {
  std::vector<svm_node> nodes;
  std::vector<svm_node*> rows;
  std::vector<double> labels;
  svm_model* model = nullptr;
  DirectLibsvm(const Eigen::MatrixXd& X, const std::vector<double>& y, double gamma, double c) : labels(y) {
    const auto d = static_cast<std::size_t>(X.cols());
    nodes.resize(static_cast<std::size_t>(X.rows()) * (d + 1));
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
      svm_node* r = nodes.data() + static_cast<std::size_t>(i) * (d + 1);
      for (std::size_t j = 0; j < d; ++j) r[j] = {static_cast<int>(j) + 1, X(i, static_cast<Eigen::Index>(j))};
      r[d] = {-1, 0.0};
      rows.push_back(r);
    }
    svm_parameter p{};
    p.svm_type = C_SVC;
    p.kernel_type = RBF;
    p.degree = 3;
    p.gamma = gamma;
    p.cache_size = 100;
    p.eps = 1e-3;
    p.C = c;
    p.nu = 0.5;
    p.p = 0.1;
    p.shrinking = 1;
    svm_problem prob{static_cast<int>(labels.size()), labels.data(), rows.data()};
    model = svm_train(&prob, &p);
  }
  ~DirectLibsvm() { svm_free_and_destroy_model(&model); }
  std::vector<double> decision_values(const Eigen::RowVectorXd& x, double* label) const {
    std::vector<svm_node> q;
    for (Eigen::Index j = 0; j < x.size(); ++j) q.push_back({static_cast<int>(j) + 1, x[j]});
    q.push_back({-1, 0.0});
    const int k = svm_get_nr_class(model);
    std::vector<double> dec(static_cast<std::size_t>(k * (k - 1) / 2));
    *label = svm_predict_values(model, q.data(), dec.data());
    return dec;
  }
};

TEST(Svm, OneVsRestScoresAreLibsvmDecisionValuesOfEachBinaryProblem) {
  const auto train = blobs(3, 30, 4, 1.0, 1.0, 6);
  const auto test = blobs(3, 15, 4, 1.0, 1.0, 7);
  Svm svm(svm_options(false, 0.7));
  svm.fit(train.X, train.y, 3);
  const Eigen::MatrixXd s = svm.scores(test.X);
  for (int k = 0; k < 3; ++k) {
    std::vector<double> y;
    for (Eigen::Index i = 0; i < train.y.size(); ++i) y.push_back(train.y[i] == k ? 1.0 : -1.0);
    const DirectLibsvm ref(train.X, y, 0.7, 1.0);
    int labels[2];
    svm_get_labels(ref.model, labels);
    for (Eigen::Index i = 0; i < test.X.rows(); ++i) {
      double label = 0;
      const double dec = ref.decision_values(test.X.row(i), &label)[0];
      EXPECT_EQ(s(i, k), labels[0] == 1 ? dec : -dec) << "class " << k << " row " << i;
      EXPECT_EQ(s(i, k) > 0, label == 1.0);
    }
  }
}

TEST(Svm, OneVsOneVotesAndPredictionsAreLibsvms) {
  const auto train = blobs(4, 25, 3, 1.0, 1.0, 8);
  const auto test = blobs(4, 15, 3, 1.0, 1.0, 9);
  Svm svm(svm_options(true, 0.7));
  svm.fit(train.X, train.y, 4);
  const DirectLibsvm ref(train.X, std::vector<double>(train.y.data(), train.y.data() + train.y.size()), 0.7, 1.0);
  int labels[4];
  svm_get_labels(ref.model, labels);
  const Eigen::MatrixXd s = svm.scores(test.X);
  const Eigen::VectorXi p = svm.predict(test.X);
  for (Eigen::Index i = 0; i < test.X.rows(); ++i) {
    double label = 0;
    const auto dec = ref.decision_values(test.X.row(i), &label);
    Eigen::RowVectorXd votes = Eigen::RowVectorXd::Zero(4);
    for (int a = 0, q = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b, ++q) votes[dec[static_cast<std::size_t>(q)] > 0 ? labels[a] : labels[b]] += 1;
    EXPECT_EQ(s.row(i), votes) << i;
    EXPECT_EQ(s.row(i).sum(), 6.0);
    EXPECT_EQ(p[i], static_cast<int>(label)) << i;
  }
}

TEST(Svm, ClassAbsentFromTrainingScoresLowest) {
  auto train = blobs(3, 20, 3, 4.0, 0.4, 10);
  Svm svm(svm_options(false));
  svm.fit(train.X, train.y, 5);  // classes 3 and 4 never appear
  EXPECT_EQ(svm.num_classes(), 5);
  const Eigen::MatrixXd s = svm.scores(train.X);
  EXPECT_TRUE((s.col(3).array() == std::numeric_limits<double>::lowest()).all());
  EXPECT_TRUE((svm.predict(train.X).array() < 3).all());
  EXPECT_EQ(svm.training_summary().support_vectors[4], 0);
  std::istringstream in(saved(svm));
  Svm loaded;
  loaded.load(in);
  EXPECT_TRUE(loaded.scores(train.X).cwiseEqual(s).all());
}

TEST(Svm, BadInputThrows) {
  const auto train = blobs(2, 10, 3, 4.0, 0.4, 11);
  Svm svm;
  EXPECT_THROW(svm.scores(train.X), std::logic_error);
  EXPECT_THROW(svm.save(std::cout), std::logic_error);
  EXPECT_THROW(svm.fit(train.X, Eigen::VectorXi::Zero(train.X.rows()), 2), std::invalid_argument);  // one class
  EXPECT_THROW(svm.fit(train.X, train.y.head(5), 2), std::invalid_argument);
  EXPECT_THROW(svm.fit(train.X, train.y, 1), std::invalid_argument);  // label 1 ≥ num_classes
  svm.fit(train.X, train.y, 2);
  EXPECT_THROW(svm.scores(Eigen::MatrixXd::Zero(2, 4)), std::invalid_argument);
  Eigen::MatrixXd bad = train.X;
  bad(0, 0) = std::nan("");
  EXPECT_THROW(svm.predict(bad), std::invalid_argument);
  EXPECT_THROW(Svm(svm_options(false, -1.0)), core::OptionError);
}

TEST(Svm, CorruptStreamsAreInputErrors) {
  const auto train = blobs(2, 10, 2, 4.0, 0.4, 12);
  Svm svm(svm_options(false));
  svm.fit(train.X, train.y, 2);
  const std::string text = saved(svm);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  for (const std::string& t : {replaced("svm 1", "svm 2"), replaced("features 2", "features 3"),
                               replaced("ints label 2\n1 -1", "ints label 2\n1 1"),
                               replaced("ints present 2\n1 1", "ints present 2\n1 7")}) {
    std::istringstream in(t);
    EXPECT_THROW(Svm().load(in), core::InputError) << t.substr(0, 80);
  }
}

}  // namespace
}  // namespace isense::har
