#include "isense/pdr/quaternion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace isense::pdr {

EulerZYX euler_zyx(const Eigen::Quaterniond& q) {
  const double q0 = q.w(), q1 = q.x(), q2 = q.y(), q3 = q.z();
  const double n2 = q.squaredNorm();
  EulerZYX e;
  e.roll = std::atan2(2 * q2 * q3 + 2 * q0 * q1, q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3);
  e.pitch = std::asin(std::clamp((2 * q0 * q2 - 2 * q1 * q3) / n2, -1.0, 1.0));
  e.yaw = std::atan2(2 * q1 * q2 + 2 * q0 * q3, q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3);
  return e;
}

Eigen::Quaterniond from_euler_zyx(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
  const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  // The product qz(yaw) qy(pitch) qx(roll) expanded.
  return Eigen::Quaterniond(cy * cp * cr + sy * sp * sr, cy * cp * sr - sy * sp * cr, cy * sp * cr + sy * cp * sr,
                            sy * cp * cr - cy * sp * sr);
}

Eigen::Quaterniond from_euler_zyx(const EulerZYX& e) { return from_euler_zyx(e.roll, e.pitch, e.yaw); }

Eigen::Quaterniond quaternion_product(const Eigen::Quaterniond& p, const Eigen::Quaterniond& q) {
  const Eigen::Vector3d pv = p.vec(), qv = q.vec();
  const Eigen::Vector3d v = p.w() * qv + q.w() * pv + pv.cross(qv);
  return Eigen::Quaterniond(p.w() * q.w() - pv.dot(qv), v.x(), v.y(), v.z());
}

Eigen::Vector3d rotate(const Eigen::Quaterniond& q, const Eigen::Vector3d& v) {
  const Eigen::Quaterniond pure(0, v.x(), v.y(), v.z());
  return quaternion_product(quaternion_product(q, pure), q.conjugate()).vec();
}

double wrap_angle(double a) {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  double w = std::remainder(a, kTwoPi);  // in [−π, π]
  if (w <= -std::numbers::pi) w += kTwoPi;
  return w;
}

Eigen::VectorXd unwrap(const Eigen::VectorXd& angles) {
  Eigen::VectorXd out = angles;
  for (Eigen::Index k = 1; k < out.size(); ++k) out[k] = out[k - 1] + wrap_angle(angles[k] - angles[k - 1]);
  return out;
}

}  // namespace isense::pdr
