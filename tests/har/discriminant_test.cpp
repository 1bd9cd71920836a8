// Known answers for LDA and Friedman's RDA (regularized QDA), plus their shared behaviour:
// log-posterior scores, absent classes, constant features, save/load, corrupt streams.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "isense/core/error.hpp"
#include "isense/har/discriminant.hpp"
#include "models_synthetic.hpp"
#include "models_test_util.hpp"

namespace isense::har {
namespace {

constexpr double kLowest = std::numeric_limits<double>::lowest();
constexpr double kTight = 1e-12;  // exact arithmetic up to a few roundings

using testing::labels;
using testing::rows;

std::string saved(const Classifier& c) {
  std::ostringstream out;
  c.save(out);
  return out.str();
}

double accuracy(const Classifier& c, const testing::LabelledSet& set) {
  return (c.predict(set.X).array() == set.y.array()).cast<double>().mean();
}

ClassifierOptions lda_options(double shrinkage) {
  ClassifierOptions o;
  o.lda_shrinkage = shrinkage;
  return o;
}

ClassifierOptions rqda_options(double lambda, double gamma) {
  ClassifierOptions o;
  o.rqda_lambda = lambda;
  o.rqda_gamma = gamma;
  return o;
}

/// Three unequal classes (priors 60, 30, 10 of 100) of anisotropic blobs in 3-D.
testing::LabelledSet unequal_blobs(std::uint64_t seed) {
  testing::Normal normal(seed);
  const Eigen::MatrixXd centre = rows({{0, 0, 0}, {1.5, 0.5, 0}, {0, 1.5, 1}});
  const int sizes[] = {60, 30, 10};
  testing::LabelledSet s{Eigen::MatrixXd(100, 3), Eigen::VectorXi(100)};
  Eigen::Index r = 0;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < sizes[k]; ++i, ++r) {
      const double a = normal(), b = normal(), c = normal();
      s.X.row(r) = centre.row(k) + Eigen::RowVector3d(a, 0.5 * a + 0.4 * b, 0.3 * c);
      s.y[r] = k;
    }
  return s;
}

// ---- LDA known answers ----------------------------------------------------------------

TEST(Lda, OneDimensionalEqualPriorsBoundaryIsTheMidpoint) {
  // Means 1 and 5, S = 2 + 2, Σ = 4/6: δ₁ − δ₀ = (5 − 1)/Σ · (x − 3) = 6(x − 3).
  Lda lda;  // default shrinkage: in 1-D (tr Σ/D)·I = Σ, so it changes nothing
  lda.fit(rows({{0}, {1}, {2}, {4}, {5}, {6}}), labels({0, 0, 0, 1, 1, 1}), 2);
  EXPECT_EQ(lda.predict(rows({{2.999}, {3.001}})), labels({0, 1}));
  const Eigen::MatrixXd s = lda.scores(rows({{3}, {4}}));
  EXPECT_NEAR(s(0, 0), std::log(0.5), kTight);
  EXPECT_NEAR(s(0, 1), std::log(0.5), kTight);
  EXPECT_NEAR(s(1, 1), -std::log1p(std::exp(-6.0)), kTight);
  EXPECT_NEAR(s(1, 0), -6.0 - std::log1p(std::exp(-6.0)), kTight);
  EXPECT_NEAR(lda.weights()(0, 1) - lda.weights()(0, 0), 6.0, kTight);
  EXPECT_EQ(lda.ridge(), 0.0);
}

TEST(Lda, HandComputedWeightsWithoutShrinkage) {
  // Class 0: mean (1, 1), S₀ = 4·I; class 1: mean (5, 1), S₁ = [2 2; 2 2]. N = 6:
  // Σ = [1 1/3; 1/3 1], Σ⁻¹ = [9/8 −3/8; −3/8 9/8], m = (7/3, 1), π = (2/3, 1/3).
  Lda lda(lda_options(0.0));
  lda.fit(rows({{0, 0}, {2, 0}, {0, 2}, {2, 2}, {4, 0}, {6, 2}}), labels({0, 0, 0, 0, 1, 1}), 2);
  EXPECT_NEAR(lda.center()(0), 7.0 / 3.0, kTight);
  EXPECT_NEAR(lda.center()(1), 1.0, kTight);
  // W_k = Σ⁻¹(μ_k − m): μ₀ − m = (−4/3, 0), μ₁ − m = (8/3, 0).
  EXPECT_NEAR(lda.weights()(0, 0), -1.5, kTight);
  EXPECT_NEAR(lda.weights()(1, 0), 0.5, kTight);
  EXPECT_NEAR(lda.weights()(0, 1), 3.0, kTight);
  EXPECT_NEAR(lda.weights()(1, 1), -1.0, kTight);
  // b_k = −½(μ_k − m)ᵀW_k + log π_k.
  EXPECT_NEAR(lda.biases()(0), -1.0 + std::log(2.0 / 3.0), kTight);
  EXPECT_NEAR(lda.biases()(1), -4.0 + std::log(1.0 / 3.0), kTight);
  // Textbook δ_k(x) = xᵀΣ⁻¹μ_k − ½μ_kᵀΣ⁻¹μ_k + log π_k at x = (4, 2), with Σ⁻¹μ₀ = (3/4,
  // 3/4), Σ⁻¹μ₁ = (21/4, −3/4): δ₀ = 3.75 + log(2/3), δ₁ = 6.75 + log(1/3).
  const double d0 = 3.75 + std::log(2.0 / 3.0), d1 = 6.75 + std::log(1.0 / 3.0);
  const double log_z = std::log(std::exp(d0) + std::exp(d1));
  const Eigen::MatrixXd s = lda.scores(rows({{4, 2}}));
  EXPECT_NEAR(s(0, 0), d0 - log_z, kTight);
  EXPECT_NEAR(s(0, 1), d1 - log_z, kTight);
  const Eigen::MatrixXd delta = lda.discriminants(rows({{4, 2}}));
  EXPECT_NEAR(delta(0, 1) - delta(0, 0), d1 - d0, kTight);  // equal up to a shared term
}

TEST(Lda, FullShrinkageIsNearestScaledMean) {
  // s = 1: Σ = (tr Σ/D)·I = (1 + 1)/2 · I for the example above, so W_k = μ_k − m.
  Lda lda(lda_options(1.0));
  lda.fit(rows({{0, 0}, {2, 0}, {0, 2}, {2, 2}, {4, 0}, {6, 2}}), labels({0, 0, 0, 0, 1, 1}), 2);
  EXPECT_NEAR(lda.weights()(0, 0), -4.0 / 3.0, kTight);
  EXPECT_NEAR(lda.weights()(1, 0), 0.0, kTight);
  EXPECT_NEAR(lda.weights()(0, 1), 8.0 / 3.0, kTight);
  EXPECT_NEAR(lda.weights()(1, 1), 0.0, kTight);
}

// ---- RQDA known answers ---------------------------------------------------------------

TEST(Rqda, LambdaZeroGammaZeroIsHandComputedQda) {
  // Class 0: mean (1, 1), Σ₀ = S₀/4 = I. Class 1: (4, 0), (6, 2), (5, 4): mean (5, 2),
  // S₁ = [2 2; 2 8], Σ₁ = S₁/3, |Σ₁| = 4/3, Σ₁⁻¹ = [2 −1/2; −1/2 1/2]. Priors 4/7, 3/7.
  Rqda q(rqda_options(0.0, 0.0));
  q.fit(rows({{0, 0}, {2, 0}, {0, 2}, {2, 2}, {4, 0}, {6, 2}, {5, 4}}),
        labels({0, 0, 0, 0, 1, 1, 1}), 2);
  EXPECT_EQ(q.ridges(), Eigen::VectorXd::Zero(2));
  // At x = (3, 3): x − μ₀ = (2, 2), quadratic form 8; x − μ₁ = (−2, 1), form 10.5.
  const double log2pi = std::log(2.0 * std::numbers::pi);
  const double ll0 = -log2pi - 4.0;
  const double ll1 = -log2pi - 0.5 * std::log(4.0 / 3.0) - 5.25;
  const Eigen::MatrixXd x = rows({{3, 3}});
  const Eigen::MatrixXd ll = q.log_likelihoods(x);
  EXPECT_NEAR(ll(0, 0), ll0, kTight);
  EXPECT_NEAR(ll(0, 1), ll1, kTight);
  const double j0 = ll0 + std::log(4.0 / 7.0), j1 = ll1 + std::log(3.0 / 7.0);
  const double log_z = std::log(std::exp(j0) + std::exp(j1));
  const Eigen::MatrixXd s = q.scores(x);
  EXPECT_NEAR(s(0, 0), j0 - log_z, kTight);
  EXPECT_NEAR(s(0, 1), j1 - log_z, kTight);
}

TEST(Rqda, LambdaAndGammaFollowFriedman) {
  // λ = ½: Σ₀(λ) = (½S₀ + ½S)/(½·4 + ½·7), S = S₀ + S₁ = [6 2; 2 12]; then γ = ½ mixes
  // in (tr/2)·I. Check L₀L₀ᵀ against the formula.
  const double lambda = 0.5, gamma = 0.5;
  Rqda q(rqda_options(lambda, gamma));
  q.fit(rows({{0, 0}, {2, 0}, {0, 2}, {2, 2}, {4, 0}, {6, 2}, {5, 4}}),
        labels({0, 0, 0, 0, 1, 1, 1}), 2);
  const Eigen::Matrix2d s0 = rows({{4, 0}, {0, 4}}), s1 = rows({{2, 2}, {2, 8}});
  const Eigen::Matrix2d pooled = s0 + s1;
  const double n_k[] = {4, 3};
  const Eigen::Matrix2d scatter[] = {s0, s1};
  for (int c = 0; c < 2; ++c) {
    Eigen::Matrix2d sigma =
        ((1 - lambda) * scatter[c] + lambda * pooled) / ((1 - lambda) * n_k[c] + lambda * 7);
    sigma = (1 - gamma) * sigma + gamma * sigma.trace() / 2 * Eigen::Matrix2d::Identity();
    const Eigen::MatrixXd& L = q.cholesky(c);
    EXPECT_LT((L * L.transpose() - sigma).norm(), kTight) << "class " << c;
  }
}

TEST(Rqda, LambdaOneGammaZeroPredictsAsLdaWithoutShrinkage) {
  const testing::LabelledSet train = unequal_blobs(1), test = unequal_blobs(2);
  Lda lda(lda_options(0.0));
  Rqda q(rqda_options(1.0, 0.0));
  lda.fit(train.X, train.y, 3);
  q.fit(train.X, train.y, 3);
  EXPECT_EQ(q.predict(test.X), lda.predict(test.X));
  EXPECT_LT((q.scores(test.X) - lda.scores(test.X)).cwiseAbs().maxCoeff(), 1e-9);
  // γ = s with λ = 1 is the same model as Lda's shrinkage s.
  Lda shrunk(lda_options(0.3));
  Rqda q_shrunk(rqda_options(1.0, 0.3));
  shrunk.fit(train.X, train.y, 3);
  q_shrunk.fit(train.X, train.y, 3);
  EXPECT_LT((q_shrunk.scores(test.X) - shrunk.scores(test.X)).cwiseAbs().maxCoeff(), 1e-9);
}

// ---- Shared behaviour -----------------------------------------------------------------

template <class Model>
class Discriminant : public ::testing::Test {};
using Models = ::testing::Types<Lda, Rqda>;
TYPED_TEST_SUITE(Discriminant, Models);

TYPED_TEST(Discriminant, BlobsAccuracyAndLogPosteriorRows) {
  const Eigen::MatrixXd means =
      rows({{0, 0, 0, 0}, {3, 0, 0, 0}, {0, 3, 0, 0}, {0, 0, 3, 0}, {0, 0, 0, 3}});
  const auto train = testing::isotropic_blobs(means, 40, 1.0, 11);
  const auto test = testing::isotropic_blobs(means, 40, 1.0, 12);
  TypeParam c;
  c.fit(train.X, train.y, 5);
  EXPECT_EQ(c.num_classes(), 5);
  EXPECT_EQ(c.num_features(), 4);
  EXPECT_GT(accuracy(c, test), 0.85) << c.name();
  const Eigen::MatrixXd s = c.scores(test.X);
  EXPECT_TRUE((s.array() <= 0.0).all());
  EXPECT_LT((s.array().exp().rowwise().sum() - 1.0).abs().maxCoeff(), 1e-12);
  // Few rows take another solve path; same values up to round-off.
  EXPECT_LT((c.scores(test.X.topRows(3)) - s.topRows(3)).cwiseAbs().maxCoeff(), 1e-12);
}

TYPED_TEST(Discriminant, AbsentClassIsNeverPredicted) {
  const auto train = testing::pca_like_set(4, 20, 6, 0.1, 5);  // classes 0..3 of 5
  TypeParam c;
  c.fit(train.X, train.y, 5);
  const Eigen::MatrixXd s = c.scores(train.X);
  EXPECT_TRUE(s.allFinite());
  EXPECT_TRUE((s.col(4).array() == kLowest).all());
  EXPECT_TRUE((c.predict(train.X).array() != 4).all());
  EXPECT_GT(accuracy(c, train), 0.9);
}

TYPED_TEST(Discriminant, ConstantFeaturesGiveFiniteScores) {
  auto train = testing::pca_like_set(3, 15, 5, 0.1, 7);
  train.X.col(2).setConstant(0.5);
  train.X.col(4).setZero();
  const ClassifierOptions none = [] {
    ClassifierOptions o = rqda_options(0.0, 0.0);
    o.lda_shrinkage = 0.0;
    return o;
  }();
  for (const ClassifierOptions& o : {ClassifierOptions{}, none}) {
    TypeParam c(o);
    c.fit(train.X, train.y, 3);
    Eigen::MatrixXd query = train.X;
    query.col(2).array() += 0.25;  // off the constant value
    EXPECT_TRUE(c.scores(query).allFinite());
    EXPECT_GT(accuracy(c, train), 0.9);
  }
  // Every feature constant and one vector per class: still finite.
  TypeParam flat(none);
  flat.fit(Eigen::MatrixXd::Ones(6, 3), labels({0, 1, 2, 0, 1, 2}), 3);
  EXPECT_TRUE(flat.scores(Eigen::MatrixXd::Zero(2, 3)).allFinite());
  TypeParam single(none);
  single.fit(train.X.topRows(3), train.y.head(3), 3);  // rows 0..2 are classes 0..2
  EXPECT_EQ(single.predict(train.X.topRows(3)), train.y.head(3));
  EXPECT_TRUE(single.scores(train.X).allFinite());
}

TYPED_TEST(Discriminant, SaveLoadRoundTripIsExact) {
  const auto train = testing::pca_like_set(4, 20, 6, 0.1, 5);
  const auto test = testing::pca_like_set(4, 10, 6, 0.1, 6);
  TypeParam c;
  c.fit(train.X, train.y, 5);
  const std::string text = saved(c);
  TypeParam loaded;
  std::istringstream in(text + "trailing");
  loaded.load(in);
  EXPECT_EQ(loaded.scores(test.X), c.scores(test.X));  // bit-identical
  EXPECT_EQ(saved(loaded), text);
  std::string rest;
  in >> rest;
  EXPECT_EQ(rest, "trailing");
}

TYPED_TEST(Discriminant, CorruptAndTruncatedStreamsAreRejected) {
  const auto train = testing::pca_like_set(3, 10, 3, 0.1, 5);
  TypeParam c;
  c.fit(train.X, train.y, 3);
  const std::string text = saved(c);
  auto rejected = [](const std::string& s) {
    std::istringstream in(s);
    TypeParam fresh;
    try {
      fresh.load(in);
    } catch (const core::InputError& e) {
      return std::string(e.what()).find("truncated or corrupt") != std::string::npos;
    }
    return false;
  };
  for (std::size_t len = 0; len + 1 < text.size(); len += 1 + len / 32)
    EXPECT_TRUE(rejected(text.substr(0, len))) << "prefix of " << len;
  std::string foreign = text;
  foreign.replace(0, c.name().size(), c.name() == "lda" ? "rqda" : "lda");
  EXPECT_TRUE(rejected(foreign));
  std::string garbage = text;
  garbage.replace(garbage.find("\nmatrix") + 1, 6, "matrxx");
  EXPECT_TRUE(rejected(garbage));
  std::string non_finite = text;  // first number of the last data line → nan
  const auto line = non_finite.rfind('\n', non_finite.rfind("end ") - 2) + 1;
  non_finite.replace(line, non_finite.find_first_of(" \n", line) - line, "nan");
  EXPECT_TRUE(rejected(non_finite));
  std::string no_class = text;
  const auto counts = no_class.find("ints counts 3\n") + 14;
  no_class.replace(counts, no_class.find('\n', counts) - counts, "0 0 0");
  EXPECT_TRUE(rejected(no_class));
}

TYPED_TEST(Discriminant, InputChecksAndUnfitted) {
  TypeParam fresh;
  EXPECT_EQ(fresh.num_features(), 0);
  EXPECT_THROW(fresh.scores(Eigen::MatrixXd::Zero(1, 3)), std::logic_error);
  const auto train = testing::pca_like_set(3, 10, 3, 0.1, 5);
  EXPECT_THROW(fresh.fit(train.X, train.y, 2), std::invalid_argument);  // label 2 ≥ 2
  EXPECT_THROW(fresh.fit(Eigen::MatrixXd(0, 3), Eigen::VectorXi(0), 3), std::invalid_argument);
  fresh.fit(train.X, train.y, 3);
  EXPECT_THROW(fresh.scores(Eigen::MatrixXd::Zero(1, 4)), std::invalid_argument);
  Eigen::MatrixXd nan = train.X.topRows(2);
  nan(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fresh.predict(nan), std::invalid_argument);
  EXPECT_EQ(fresh.scores(Eigen::MatrixXd(0, 3)).rows(), 0);
  const auto clone = fresh.clone_unfitted();
  EXPECT_EQ(clone->name(), fresh.name());
  EXPECT_EQ(clone->num_features(), 0);
}

TYPED_TEST(Discriminant, ThreadCountDoesNotChangeResults) {
  ClassifierOptions one, two;
  one.threads = 1;
  two.threads = 2;
  // More rows than one LDA scatter chunk and one query block.
  const auto big = testing::pca_like_set(4, 700, 6, 0.1, 9);
  TypeParam a(one), b(two);
  a.fit(big.X, big.y, 4);
  b.fit(big.X, big.y, 4);
  EXPECT_EQ(a.scores(big.X), b.scores(big.X));
  EXPECT_EQ(saved(a), saved(b));
}

}  // namespace
}  // namespace isense::har
