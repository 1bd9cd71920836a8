#include "isense/pdr/ahrs.hpp"

#include <cmath>
#include <string>

#include "isense/core/error.hpp"
#include "isense/pdr/quaternion.hpp"

namespace isense::pdr {

namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr const char* kMethodNames[] = {"madgwick", "mahony", "gyro"};
/// Below this a gradient is rounding noise; normalising it would kick a perfect estimate.
constexpr double kTinyGradient = 1e-12;

Vector3d row(const Eigen::MatrixX3d& m, Eigen::Index k) { return m.row(k).transpose(); }

/// exp(½ θ) for the rotation vector θ = ω dt: the exact rotation over a step of constant rate.
Quaterniond rotation_increment(const Vector3d& theta) {
  const double angle = theta.norm();
  if (angle < 1e-9) return Quaterniond(1, theta.x() / 2, theta.y() / 2, theta.z() / 2).normalized();
  const Vector3d axis = theta / angle * std::sin(angle / 2);
  return Quaterniond(std::cos(angle / 2), axis.x(), axis.y(), axis.z());
}

Quaterniond yaw_rotation(double yaw) { return from_euler_zyx(0, 0, yaw); }

/// The Earth field in the frame whose x axis is its horizontal direction (Madgwick's b).
Vector3d horizontal_reference(const Quaterniond& q, const Vector3d& m_unit) {
  const Vector3d h = rotate(q, m_unit);
  return Vector3d(std::hypot(h.x(), h.y()), 0, h.z());
}

struct Initial {
  double roll = 0, pitch = 0;
  std::optional<double> mag_yaw;  ///< sensor yaw from magnetic north
};

Initial initial_attitude(const UnitRecording& u, const AhrsOptions& o, bool with_mag) {
  Vector3d a = Vector3d::Zero(), m = Vector3d::Zero();
  Eigen::Index n = 0;
  for (Eigen::Index k = 0; k < u.accel.rows(); ++k) {
    if (k > 0 && (u.time[k] - u.time[0] > o.init_window || u.gyro.row(k).norm() > o.init_max_rate)) break;
    a += row(u.accel, k);
    if (with_mag) m += row(u.mag, k);
    ++n;
  }
  Initial init;
  init.roll = std::atan2(a.y(), a.z());
  init.pitch = std::atan2(-a.x(), std::hypot(a.y(), a.z()));
  if (with_mag && m.norm() > 0) {
    const Vector3d h = rotate(from_euler_zyx(init.roll, init.pitch, 0), m);
    init.mag_yaw = std::atan2(-h.y(), h.x());
  }
  return init;
}

/// Madgwick's normalised gradient ∇f = Jᵀf of |q* d q − s|²/2 for gravity d = (0, 0, 1)
/// and, with mag, the field b = (bx, 0, bz); q = (q0, q1, q2, q3) = q_GS.
Eigen::Vector4d madgwick_gradient(const Quaterniond& q, const Vector3d& a, const Vector3d* m, const Vector3d& b) {
  const double q0 = q.w(), q1 = q.x(), q2 = q.y(), q3 = q.z();
  Eigen::Matrix<double, 6, 4> J;
  Eigen::Matrix<double, 6, 1> f;
  f.head<3>() << 2 * (q1 * q3 - q0 * q2) - a.x(), 2 * (q0 * q1 + q2 * q3) - a.y(), 1 - 2 * (q1 * q1 + q2 * q2) - a.z();
  J.topRows<3>() << -2 * q2, 2 * q3, -2 * q0, 2 * q1,  //
      2 * q1, 2 * q0, 2 * q3, 2 * q2,                   //
      0, -4 * q1, -4 * q2, 0;
  if (!m) return (J.topRows<3>().transpose() * f.head<3>());
  const double bx = b.x(), bz = b.z();
  f.tail<3>() << bx * (1 - 2 * (q2 * q2 + q3 * q3)) + 2 * bz * (q1 * q3 - q0 * q2) - m->x(),
      2 * bx * (q1 * q2 - q0 * q3) + 2 * bz * (q0 * q1 + q2 * q3) - m->y(),
      2 * bx * (q0 * q2 + q1 * q3) + bz * (1 - 2 * (q1 * q1 + q2 * q2)) - m->z();
  J.bottomRows<3>() << -2 * bz * q2, 2 * bz * q3, -4 * bx * q2 - 2 * bz * q0, -4 * bx * q3 + 2 * bz * q1,  //
      -2 * bx * q3 + 2 * bz * q1, 2 * bx * q2 + 2 * bz * q0, 2 * bx * q1 + 2 * bz * q3, -2 * bx * q0 + 2 * bz * q2,
      2 * bx * q2, 2 * bx * q3 - 4 * bz * q1, 2 * bx * q0 - 4 * bz * q2, 2 * bx * q1;
  return J.transpose() * f;
}

}  // namespace

const char* to_string(AhrsMethod m) { return kMethodNames[static_cast<int>(m)]; }

std::optional<AhrsMethod> ahrs_method_from_string(std::string_view name) {
  for (int i = 0; i < 3; ++i)
    if (name == kMethodNames[i]) return static_cast<AhrsMethod>(i);
  return std::nullopt;
}

void AhrsOptions::Validate() const {
  const auto nonneg = [](double v) { return std::isfinite(v) && v >= 0; };
  if (!nonneg(beta)) throw core::OptionError("beta", "must be finite and >= 0");
  if (!nonneg(mahony_kp)) throw core::OptionError("mahony_kp", "must be finite and >= 0");
  if (!nonneg(mahony_ki)) throw core::OptionError("mahony_ki", "must be finite and >= 0");
  if (!nonneg(accel_rejection)) throw core::OptionError("accel_rejection", "must be finite and >= 0 (0 = off)");
  if (!(std::isfinite(gravity) && gravity > 0)) throw core::OptionError("gravity", "must be finite and > 0");
  if (!nonneg(init_window)) throw core::OptionError("init_window", "must be finite and >= 0");
  if (!(std::isfinite(init_max_rate) && init_max_rate > 0))
    throw core::OptionError("init_max_rate", "must be finite and > 0");
  if (initial && !(initial->coeffs().allFinite() && std::abs(initial->norm() - 1) <= 1e-3))
    throw core::OptionError("initial", "must be a unit quaternion (norm within 1e-3 of 1)");
}

std::vector<Quaterniond> estimate_orientation(const UnitRecording& u, const AhrsOptions& o) {
  o.Validate();
  u.Validate(to_string(u.unit));
  const bool with_mag = o.use_mag && u.has_mag() && o.method != AhrsMethod::kGyroOnly;
  const Initial init = initial_attitude(u, o, with_mag);
  // The filter runs in the magnetic frame; `to_reported` turns its yaw into yaw from the start.
  const double ref_yaw = init.mag_yaw.value_or(0);
  const Quaterniond to_reported = yaw_rotation(-ref_yaw);
  const Quaterniond start = o.initial ? o.initial->normalized() : from_euler_zyx(init.roll, init.pitch, 0);
  Quaterniond q = quaternion_product(yaw_rotation(ref_yaw), start).normalized();

  const std::size_t n = u.size();
  std::vector<Quaterniond> out(n);
  out[0] = quaternion_product(to_reported, q).normalized();
  Vector3d integral = Vector3d::Zero();
  for (std::size_t i = 1; i < n; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double dt = u.time[k] - u.time[k - 1];
    Vector3d omega = 0.5 * (row(u.gyro, k - 1) + row(u.gyro, k));
    const Vector3d a_raw = row(u.accel, k);
    const double a_norm = a_raw.norm();
    const bool correct = o.method != AhrsMethod::kGyroOnly && a_norm > 0 &&
                         !(o.accel_rejection > 0 && std::abs(a_norm / o.gravity - 1) > o.accel_rejection);
    Vector3d m_unit = Vector3d::Zero();
    bool use_m = false;
    if (correct && with_mag) {
      const Vector3d m = row(u.mag, k);
      use_m = m.norm() > 0;
      if (use_m) m_unit = m.normalized();
    }
    if (correct && o.method == AhrsMethod::kMahony) {
      const Vector3d a = a_raw / a_norm;
      Vector3d e = a.cross(rotate(q.conjugate(), Vector3d::UnitZ()));
      if (use_m) e += m_unit.cross(rotate(q.conjugate(), horizontal_reference(q, m_unit)));
      if (o.mahony_ki > 0) integral += e * dt;
      omega += o.mahony_kp * e + o.mahony_ki * integral;
    }
    q = quaternion_product(q, rotation_increment(omega * dt)).normalized();
    if (correct && o.method == AhrsMethod::kMadgwick) {
      const Vector3d a = a_raw / a_norm;
      const Vector3d b = use_m ? horizontal_reference(q, m_unit) : Vector3d::Zero();
      const Eigen::Vector4d g = madgwick_gradient(q, a, use_m ? &m_unit : nullptr, b);
      const double gn = g.norm();
      if (gn > kTinyGradient) {
        const Eigen::Vector4d step = -o.beta * dt * g / gn;
        q = Quaterniond(q.w() + step[0], q.x() + step[1], q.y() + step[2], q.z() + step[3]).normalized();
      }
    }
    out[i] = quaternion_product(to_reported, q).normalized();
  }
  return out;
}

void fill_missing_orientation(Recording& recording, const AhrsOptions& options) {
  for (UnitRecording& u : recording.units)
    if (!u.has_orientation()) u.orientation = estimate_orientation(u, options);
}

}  // namespace isense::pdr
