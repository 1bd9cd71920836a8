#include "isense/pdr/ahrs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "isense/core/error.hpp"
#include "isense/pdr/quaternion.hpp"

namespace isense::pdr {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;
constexpr double kG = 9.80665;
const Eigen::Vector3d kField(0.21, 0, -0.43);  // Earth field in the magnetic frame (x north, z up), gauss

/// Truth q_GS(t) and its body rate ω_S(t).
struct Motion {
  std::function<Eigen::Quaterniond(double)> q;
  std::function<Eigen::Vector3d(double)> omega;
};

/// Perfect sensors on times `t`: f_S = q*(0,0,g)q, m_S = q* b q.
UnitRecording synthesize(const Motion& m, const Eigen::VectorXd& t, bool with_mag) {
  UnitRecording u;
  u.unit = BodyUnit::kRightFoot;
  u.time = t;
  u.accel.resize(t.size(), 3);
  u.gyro.resize(t.size(), 3);
  if (with_mag) u.mag.resize(t.size(), 3);
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    const Eigen::Quaterniond q = m.q(t[k]);
    u.accel.row(k) = rotate(q.conjugate(), Eigen::Vector3d(0, 0, kG)).transpose();
    u.gyro.row(k) = m.omega(t[k]).transpose();
    if (with_mag) u.mag.row(k) = rotate(q.conjugate(), kField).transpose();
  }
  return u;
}

Eigen::VectorXd uniform_time(double seconds, double rate) {
  return Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(seconds * rate) + 1, 0, seconds);
}

/// 100 Hz ± 30 % jitter, optionally with a 0.4 s gap at t ≈ 5 s.
Eigen::VectorXd jittered_time(double seconds, bool gap) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(0.007, 0.013);
  std::vector<double> t{0};
  while (t.back() < seconds) t.push_back(t.back() + (gap && std::abs(t.back() - 5) < 0.005 ? 0.4 : jitter(rng)));
  return Eigen::Map<Eigen::VectorXd>(t.data(), static_cast<Eigen::Index>(t.size()));
}

/// Constant turn rate about the vertical with a constant tilt: ω_S = q_tilt* (0,0,r) q_tilt.
Motion turning(double yaw0, double rate, double roll, double pitch) {
  const Eigen::Quaterniond tilt = from_euler_zyx(roll, pitch, 0);
  const Eigen::Vector3d w = rotate(tilt.conjugate(), Eigen::Vector3d(0, 0, rate));
  return {[=](double t) { return quaternion_product(from_euler_zyx(0, 0, yaw0 + rate * t), tilt); },
          [=](double) { return w; }};
}

/// Turning while pitching back and forth: q = qz(α) qy(β) qx(φ0), α = ψ0 + r t, β = A sin(Ω t).
Motion wobbling(double yaw0) {
  const double r = 0.6, amp = 25 * kDeg, freq = 2.0, roll = 10 * kDeg;
  const auto qy = [=](double t) { return from_euler_zyx(0, amp * std::sin(freq * t), 0); };
  const Eigen::Quaterniond qx = from_euler_zyx(roll, 0, 0);
  return {[=](double t) {
            return quaternion_product(quaternion_product(from_euler_zyx(0, 0, yaw0 + r * t), qy(t)), qx);
          },
          [=](double t) {
            const Eigen::Vector3d about_y(0, amp * freq * std::cos(freq * t), 0);
            const Eigen::Vector3d about_z = rotate(qy(t).conjugate(), Eigen::Vector3d(0, 0, r));
            return rotate(qx.conjugate(), about_z + about_y);
          }};
}

/// Largest angle between estimate and truth seen in the reported frame (yaw from the start).
double max_error(const std::vector<Eigen::Quaterniond>& est, const Motion& m, const Eigen::VectorXd& t, double yaw0,
                 double from_time = 0) {
  const Eigen::Quaterniond to_start = from_euler_zyx(0, 0, -yaw0);
  double worst = 0;
  for (Eigen::Index k = 0; k < t.size(); ++k)
    if (t[k] >= from_time)
      worst = std::max(worst, est[static_cast<std::size_t>(k)].angularDistance(quaternion_product(to_start, m.q(t[k]))));
  return worst;
}

AhrsOptions with_method(AhrsMethod method) {
  AhrsOptions o;
  o.method = method;
  return o;
}

TEST(Ahrs, GyroOnlyIntegratesNonUniformStepsWithin1e3Rad) {
  const Motion m = turning(0, 0.8, 12 * kDeg, -7 * kDeg);
  const Eigen::VectorXd t = jittered_time(10, true);
  const auto est = estimate_orientation(synthesize(m, t, false), with_method(AhrsMethod::kGyroOnly));
  ASSERT_EQ(est.size(), static_cast<std::size_t>(t.size()));
  EXPECT_LT(max_error(est, m, t, 0), 1e-3);
  // The heading is the integrated turn: 0.8 rad/s for the whole record, unwrapped.
  Eigen::VectorXd yaw(t.size());
  for (Eigen::Index k = 0; k < t.size(); ++k) yaw[k] = euler_zyx(est[static_cast<std::size_t>(k)]).yaw;
  EXPECT_NEAR(unwrap(yaw)[t.size() - 1], 0.8 * t[t.size() - 1], 1e-3);
}

TEST(Ahrs, MadgwickWithMagTracksWithin1DegreeAndReportsYawFromTheStart) {
  // The walker starts facing 40° from magnetic north; the report puts that at yaw 0. (A
  // gap in the wobble would be bridged by the mean rate of its ends: a real error.)
  const double yaw0 = 40 * kDeg;
  for (const auto& [m, gap] : {std::pair{turning(yaw0, 0.7, 8 * kDeg, 15 * kDeg), true}, std::pair{wobbling(yaw0), false}}) {
    const Eigen::VectorXd t = jittered_time(10, gap);
    const UnitRecording u = synthesize(m, t, true);
    const auto est = estimate_orientation(u, {});
    EXPECT_LT(max_error(est, m, t, yaw0), 1 * kDeg);
    EXPECT_NEAR(euler_zyx(est[0]).yaw, 0, 1e-9);
  }
}

TEST(Ahrs, MahonyAndImuOnlyMadgwickTrackAWobblingTurn) {
  const Motion m = wobbling(0);
  const Eigen::VectorXd t = uniform_time(10, 100);
  for (const AhrsMethod method : {AhrsMethod::kMahony, AhrsMethod::kMadgwick})
    for (const bool mag : {false, true}) {
      const auto est = estimate_orientation(synthesize(m, t, mag), with_method(method));
      EXPECT_LT(max_error(est, m, t, 0), 1 * kDeg) << to_string(method) << " mag " << mag;
    }
}

TEST(Ahrs, StaticUnitConvergesToRollAndPitchFromAWrongStart) {
  const double roll = 20 * kDeg, pitch = -10 * kDeg;
  const Motion still{[=](double) { return from_euler_zyx(roll, pitch, 0); }, [](double) { return Eigen::Vector3d::Zero().eval(); }};
  const Eigen::VectorXd t = uniform_time(20, 100);
  const UnitRecording u = synthesize(still, t, false);
  for (const AhrsMethod method : {AhrsMethod::kMadgwick, AhrsMethod::kMahony}) {
    AhrsOptions o = with_method(method);
    o.initial = Eigen::Quaterniond::Identity();  // 22° off; the correction also turns yaw by ~roll·pitch/2
    const auto est = estimate_orientation(u, o);
    EXPECT_GT(est[0].angularDistance(still.q(0)), 20 * kDeg);
    const EulerZYX e = euler_zyx(est.back());
    EXPECT_NEAR(e.roll, roll, 0.2 * kDeg) << to_string(method);
    EXPECT_NEAR(e.pitch, pitch, 0.2 * kDeg) << to_string(method);
  }
  // Without an override, the first static samples give the tilt at once.
  for (const AhrsMethod method : {AhrsMethod::kMadgwick, AhrsMethod::kMahony, AhrsMethod::kGyroOnly}) {
    const auto est = estimate_orientation(u, with_method(method));
    EXPECT_LT(est[0].angularDistance(still.q(0)), 1e-12) << to_string(method);
    EXPECT_LT(est.back().angularDistance(still.q(0)), 1e-3) << to_string(method);
  }
}

TEST(Ahrs, AccelRejectionSkipsCorrectionsDuringStrongMotion) {
  const double roll = 20 * kDeg;
  const Motion still{[=](double) { return from_euler_zyx(roll, 0, 0); }, [](double) { return Eigen::Vector3d::Zero().eval(); }};
  const Eigen::VectorXd t = uniform_time(5, 100);
  UnitRecording u = synthesize(still, t, false);
  u.accel *= 1.5;  // 0.5 g of linear acceleration along gravity: the direction is still right
  AhrsOptions o;
  o.initial = Eigen::Quaterniond::Identity();
  o.accel_rejection = 0.2;
  EXPECT_NEAR(euler_zyx(estimate_orientation(u, o).back()).roll, 0, 1e-12);  // never corrected
  o.accel_rejection = 0;
  EXPECT_NEAR(euler_zyx(estimate_orientation(u, o).back()).roll, roll, 0.2 * kDeg);
}

TEST(Ahrs, FillMissingOrientationKeepsDeviceOrientation) {
  const Motion m = turning(0, 0.5, 0, 0);
  const Eigen::VectorXd t = uniform_time(2, 100);
  Recording rec;
  rec.units.push_back(synthesize(m, t, false));
  UnitRecording chest = synthesize(m, t, false);
  chest.unit = BodyUnit::kChest;
  chest.orientation.assign(chest.size(), Eigen::Quaterniond(0, 1, 0, 0));
  rec.units.push_back(chest);
  fill_missing_orientation(rec, with_method(AhrsMethod::kGyroOnly));
  ASSERT_TRUE(rec.units[0].has_orientation());
  EXPECT_LT(max_error(rec.units[0].orientation, m, t, 0), 1e-9);
  EXPECT_EQ(rec.units[1].orientation[5].coeffs(), Eigen::Quaterniond(0, 1, 0, 0).coeffs());
}

TEST(Ahrs, BadOptionsAndRecordingsAreRejected) {
  const UnitRecording u = synthesize(turning(0, 0.1, 0, 0), uniform_time(1, 10), false);
  AhrsOptions o;
  o.beta = -1;
  EXPECT_THROW(estimate_orientation(u, o), core::OptionError);
  o = {};
  o.initial = Eigen::Quaterniond(2, 0, 0, 0);
  EXPECT_THROW(estimate_orientation(u, o), core::OptionError);
  o = {};
  o.init_max_rate = 0;
  EXPECT_THROW(estimate_orientation(u, o), core::OptionError);
  UnitRecording bad = u;
  bad.time[3] = bad.time[2];
  EXPECT_THROW(estimate_orientation(bad, {}), std::invalid_argument);
  EXPECT_EQ(ahrs_method_from_string("mahony"), AhrsMethod::kMahony);
  EXPECT_EQ(ahrs_method_from_string("kalman"), std::nullopt);
}

}  // namespace
}  // namespace isense::pdr
