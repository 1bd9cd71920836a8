// PCA (thesis Sec. 4.4.1.1): known covariances, an SVD cross-check, the sign convention,
// transform, save/load, bad input.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>
#include <sstream>

#include "isense/core/error.hpp"
#include "isense/har/pca.hpp"

namespace isense::har {
namespace {

constexpr double kTol = 1e-10;

TEST(Pca, PointsOnALineGiveTheLineAsFirstComponent) {
  const Eigen::Vector3d u = Eigen::Vector3d(1.0, 2.0, 2.0) / 3.0;
  const Eigen::RowVector3d centre(5.0, -1.0, 2.0);
  const double t[] = {-2.0, -1.0, 0.0, 1.5, 1.5};  // mean 0, Σt² = 9.5
  Eigen::MatrixXd X(5, 3);
  for (int i = 0; i < 5; ++i) X.row(i) = centre + t[i] * u.transpose();
  Pca pca;
  pca.fit(X, 3);
  EXPECT_TRUE(pca.mean.isApprox(centre, kTol));
  // Largest |entry| positive: entries 2/3 tie, the first of them (index 1) decides.
  EXPECT_TRUE(pca.components.col(0).isApprox(u, kTol));
  EXPECT_NEAR(pca.explained_variance[0], 9.5 / 4.0, kTol);  // N − 1 normalization
  EXPECT_NEAR(pca.explained_variance[1], 0.0, kTol);
  EXPECT_NEAR(pca.explained_variance[2], 0.0, kTol);
  const Eigen::MatrixXd Z = pca.transform(X);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(Z(i, 0), t[i], kTol);
  EXPECT_LT(Z.rightCols(2).cwiseAbs().maxCoeff(), kTol);
}

TEST(Pca, HandComputedEigenvaluesOfAKnownCovariance) {
  // Four points (±a, 0, 0), (0, ±b, 0) around c: covariance diag(2a²/3, 2b²/3, 0).
  const double a = 3.0, b = 1.0;
  const Eigen::RowVector3d c(1.0, 2.0, 3.0);
  Eigen::MatrixXd X(4, 3);
  X << a, 0, 0, -a, 0, 0, 0, b, 0, 0, -b, 0;
  X.rowwise() += c;
  Pca pca;
  pca.fit(X, 2);
  ASSERT_EQ(pca.components.cols(), 2);
  ASSERT_EQ(pca.explained_variance.size(), 2);
  EXPECT_NEAR(pca.explained_variance[0], 2 * a * a / 3, kTol);
  EXPECT_NEAR(pca.explained_variance[1], 2 * b * b / 3, kTol);
  EXPECT_TRUE(pca.components.col(0).isApprox(Eigen::Vector3d::UnitX(), kTol));
  EXPECT_TRUE(pca.components.col(1).isApprox(Eigen::Vector3d::UnitY(), kTol));
  EXPECT_LT(pca.transform(c).norm(), kTol);  // the mean maps to 0
}

Eigen::MatrixXd correlated(int n, int d, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd Z(n, d), A(d, d);
  for (auto* m : {&Z, &A})
    for (Eigen::Index i = 0; i < m->size(); ++i) m->data()[i] = g(rng);
  return (Z * A).rowwise() + Eigen::RowVectorXd::LinSpaced(d, 0.0, 1.0);
}

TEST(Pca, AgreesWithTheSvdOfTheCentredData) {
  const Eigen::MatrixXd X = correlated(200, 8, 1);
  Pca pca;
  pca.fit(X, 8);
  const Eigen::MatrixXd Xc = X.rowwise() - X.colwise().mean();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Xc, Eigen::ComputeThinV);
  for (int k = 0; k < 8; ++k) {
    const double s = svd.singularValues()[k];
    EXPECT_NEAR(pca.explained_variance[k], s * s / 199.0, kTol * s * s);
    // Same direction up to sign.
    EXPECT_NEAR(std::abs(pca.components.col(k).dot(svd.matrixV().col(k))), 1.0, 1e-9);
  }
  for (int k = 1; k < 8; ++k) EXPECT_GE(pca.explained_variance[k - 1], pca.explained_variance[k]);
  EXPECT_TRUE((pca.components.transpose() * pca.components).isApprox(Eigen::MatrixXd::Identity(8, 8), kTol));
  // All components: transform is a rotation, so it can be undone.
  const Eigen::MatrixXd back = (pca.transform(X) * pca.components.transpose()).rowwise() + pca.mean;
  EXPECT_TRUE(back.isApprox(X, kTol));
}

TEST(Pca, SignConventionMakesTheLargestEntryPositive) {
  const Eigen::MatrixXd X = correlated(100, 6, 2);
  Pca a, b;
  a.fit(X, 4);
  b.fit(-X, 4);  // negated data: same covariance, the solver may return other signs
  for (int k = 0; k < 4; ++k) {
    Eigen::Index i = 0;
    a.components.col(k).cwiseAbs().maxCoeff(&i);
    EXPECT_GT(a.components(i, k), 0.0);
  }
  EXPECT_TRUE(a.components.isApprox(b.components, 1e-9));
}

TEST(Pca, KeepsTheLeadingComponentsOfTheFullDecomposition) {
  const Eigen::MatrixXd X = correlated(60, 7, 3);
  Pca full, three;
  full.fit(X, 7);
  three.fit(X, 3);
  EXPECT_TRUE(three.components.isApprox(full.components.leftCols(3), kTol));
  EXPECT_TRUE(three.explained_variance.isApprox(full.explained_variance.head(3), kTol));
  EXPECT_EQ(three.transform(X).cols(), 3);
}

TEST(Pca, SaveLoadIsExact) {
  Pca pca;
  pca.fit(correlated(50, 5, 4), 3);
  std::ostringstream out;
  pca.save(out);
  const std::string text = out.str();
  Pca loaded;
  std::istringstream in(text);
  loaded.load(in);
  EXPECT_EQ(loaded.mean, pca.mean);
  EXPECT_EQ(loaded.components, pca.components);
  EXPECT_EQ(loaded.explained_variance, pca.explained_variance);
  for (std::size_t cut = 0; cut < text.size(); cut += text.size() / 11 + 1) {
    std::istringstream part(text.substr(0, cut));
    EXPECT_THROW(Pca().load(part), core::InputError) << cut;
  }
}

TEST(Pca, BadInputThrows) {
  const Eigen::MatrixXd X = correlated(10, 4, 5);
  Pca pca;
  EXPECT_THROW(pca.fit(X, 5), std::invalid_argument);
  EXPECT_THROW(pca.fit(X, 0), std::invalid_argument);
  EXPECT_THROW(pca.fit(X.topRows(1), 1), std::invalid_argument);
  EXPECT_THROW(pca.transform(X), std::logic_error);
  pca.fit(X, 2);
  EXPECT_THROW(pca.transform(Eigen::MatrixXd::Zero(2, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace isense::har
