#include "isense/pdr/quaternion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace isense::pdr {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Matrix3d zyx_matrix(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Random angles in the full ranges, pitch kept 0.1 rad away from gimbal lock.
struct RandomAngles {
  std::mt19937 rng{20240601};
  std::uniform_real_distribution<double> full{-kPi, kPi}, pitch{-kPi / 2 + 0.1, kPi / 2 - 0.1};
  EulerZYX next() { return {full(rng), pitch(rng), full(rng)}; }
};

TEST(EulerZyx, EquationA10MatchesRotationMatrices) {
  RandomAngles r;
  for (int i = 0; i < 1000; ++i) {
    const EulerZYX e = r.next();
    const Eigen::Quaterniond q(zyx_matrix(e.roll, e.pitch, e.yaw));
    for (const Eigen::Quaterniond& s : {q, Eigen::Quaterniond(-q.coeffs())}) {  // q and −q: one rotation
      const EulerZYX got = euler_zyx(s);
      EXPECT_NEAR(wrap_angle(got.roll - e.roll), 0, 1e-12) << i;
      EXPECT_NEAR(got.pitch, e.pitch, 1e-12) << i;
      EXPECT_NEAR(wrap_angle(got.yaw - e.yaw), 0, 1e-12) << i;
    }
  }
}

TEST(EulerZyx, AllFourQuadrantsAndKnownAnswers) {
  for (double yaw : {0.3, 1.9, 3.0, -0.3, -1.9, -3.0}) EXPECT_NEAR(euler_zyx(from_euler_zyx(0, 0, yaw)).yaw, yaw, 1e-14);
  for (double roll : {0.4, 2.5, -0.4, -2.5}) EXPECT_NEAR(euler_zyx(from_euler_zyx(roll, 0, 0)).roll, roll, 1e-14);
  // 90° about z: (w, z) = (cos 45°, sin 45°).
  const Eigen::Quaterniond qz(std::sqrt(0.5), 0, 0, std::sqrt(0.5));
  EXPECT_NEAR(euler_zyx(qz).yaw, kPi / 2, 1e-15);
  EXPECT_NEAR(euler_zyx(Eigen::Quaterniond::Identity()).pitch, 0, 0);
}

TEST(EulerZyx, GimbalLockAndNonUnitInputGiveNoNaN) {
  const Eigen::Quaterniond q = from_euler_zyx(0.2, kPi / 2, 0.1);
  const Eigen::Quaterniond scaled(q.coeffs() * 1.0000001);
  for (const Eigen::Quaterniond& s : {q, scaled}) {
    const EulerZYX e = euler_zyx(s);
    EXPECT_NEAR(e.pitch, kPi / 2, 1e-6);
    EXPECT_TRUE(std::isfinite(e.roll) && std::isfinite(e.yaw));
  }
  EXPECT_NEAR(euler_zyx(Eigen::Quaterniond(2, 0, 0, 0)).pitch, 0, 0);
}

TEST(FromEulerZyx, EqualsRzRyRxAndInvertsEquationA10) {
  RandomAngles r;
  for (int i = 0; i < 1000; ++i) {
    const EulerZYX e = r.next();
    const Eigen::Quaterniond q = from_euler_zyx(e);
    EXPECT_NEAR(q.norm(), 1, 1e-15);
    EXPECT_LT((q.toRotationMatrix() - zyx_matrix(e.roll, e.pitch, e.yaw)).norm(), 1e-14) << i;
    const EulerZYX back = euler_zyx(q);
    const Eigen::Quaterniond again = from_euler_zyx(back);
    EXPECT_LT(std::min((again.coeffs() - q.coeffs()).norm(), (again.coeffs() + q.coeffs()).norm()), 1e-14) << i;
  }
}

TEST(QuaternionProduct, EquationA5EqualsEigensHamiltonProduct) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Quaterniond p(n(rng), n(rng), n(rng), n(rng)), q(n(rng), n(rng), n(rng), n(rng));
    EXPECT_LT((quaternion_product(p, q).coeffs() - (p * q).coeffs()).norm(), 1e-13) << i;
  }
  // i j = k, j i = −k (Eq. A.3).
  const Eigen::Quaterniond i(0, 1, 0, 0), j(0, 0, 1, 0);
  EXPECT_EQ(quaternion_product(i, j).coeffs(), Eigen::Quaterniond(0, 0, 0, 1).coeffs());
  EXPECT_EQ(quaternion_product(j, i).coeffs(), Eigen::Quaterniond(0, 0, 0, -1).coeffs());
}

TEST(Rotate, EquationA8EqualsTheRotationMatrix) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n;
  for (int k = 0; k < 500; ++k) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
    const Eigen::Vector3d v(n(rng), n(rng), n(rng));
    EXPECT_LT((rotate(q, v) - q.toRotationMatrix() * v).norm(), 1e-13) << k;
    EXPECT_LT((rotate(q.conjugate(), rotate(q, v)) - v).norm(), 1e-13) << k;
  }
  // 2θ about u for q = cos θ + u sin θ: θ = 45° about z turns x into y.
  const Eigen::Vector3d y = rotate(from_euler_zyx(0, 0, kPi / 2), Eigen::Vector3d::UnitX());
  EXPECT_LT((y - Eigen::Vector3d::UnitY()).norm(), 1e-15);
}

TEST(Unwrap, MakesAYawSeriesContinuous) {
  EXPECT_DOUBLE_EQ(wrap_angle(3 * kPi / 2), -kPi / 2);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(0.5 + 6 * kPi), 0.5);
  // A steady turn of 0.3 rad per sample, 5 laps, wrapped into (−π, π].
  Eigen::VectorXd truth(100), wrapped(100);
  for (int k = 0; k < 100; ++k) {
    truth[k] = 1.0 + 0.3 * k;
    wrapped[k] = wrap_angle(truth[k]);
  }
  EXPECT_LT((unwrap(wrapped) - truth).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((unwrap(-wrapped) + truth).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(unwrap(Eigen::VectorXd()).size(), 0);
}

}  // namespace
}  // namespace isense::pdr
