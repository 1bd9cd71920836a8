#pragma once
/// Quaternions and Euler angles, thesis Appendix A, on Eigen::Quaterniond (w, x, y, z) =
/// (q0, q1, q2, q3). Rotations follow recording.hpp: q_GS rotates sensor-frame vectors
/// into the navigation frame, v_G = q v_S q* (Eq. 5.1 / A.8).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace isense::pdr {

/// ZYX (aerospace) Euler angles, rad: q = Rz(yaw) Ry(pitch) Rx(roll) (Sec. A.2).
struct EulerZYX {
  double roll = 0;   ///< φ, in (−π, π]
  double pitch = 0;  ///< θ, in [−π/2, π/2]
  double yaw = 0;    ///< ψ, in (−π, π] (the thesis's [0, 2π) shifted; unwrap for continuity)
};

/// Eq. (A.10), atan2 over all four quadrants. q need not be exactly unit: the pitch
/// argument is divided by |q|² and clamped to [−1, 1], so rounding cannot give NaN.
EulerZYX euler_zyx(const Eigen::Quaterniond& q);

/// The unit quaternion of Rz(yaw) Ry(pitch) Rx(roll); inverse of euler_zyx away from
/// gimbal lock (|pitch| = π/2).
Eigen::Quaterniond from_euler_zyx(double roll, double pitch, double yaw);
Eigen::Quaterniond from_euler_zyx(const EulerZYX& e);

/// Eq. (A.5): pq = p0q0 − p·q + p0 q + q0 p + p × q.
Eigen::Quaterniond quaternion_product(const Eigen::Quaterniond& p, const Eigen::Quaterniond& q);

/// Eq. (A.8): q v q*, v taken as a quaternion with zero scalar part, by two products
/// (A.5). Equals q.toRotationMatrix() * v for unit q.
Eigen::Vector3d rotate(const Eigen::Quaterniond& q, const Eigen::Vector3d& v);

/// The angle a + 2πk in (−π, π].
double wrap_angle(double a);

/// Adds multiples of 2π so consecutive samples differ by at most π (e.g. a yaw series
/// crossing ±π becomes continuous). The first sample is kept.
Eigen::VectorXd unwrap(const Eigen::VectorXd& angles);

}  // namespace isense::pdr
