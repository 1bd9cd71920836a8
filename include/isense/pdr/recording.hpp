#pragma once
/// Body-worn inertial/magnetic recordings and simulation ground truth (thesis Ch. 5).
///
/// Conventions (docs/pdr.md): SI units; the navigation frame is z-up (ENU-like, x the
/// initial walking direction after the Xsens "alignment reset", Sec. 5.2); a unit's
/// orientation q_GS rotates sensor-frame vectors into the navigation frame,
/// v_G = q_GS v_S q_GS* (Eq. 5.1, Appendix A), stored as Eigen::Quaterniond (w, x, y, z).
/// A unit at rest reads specific force f_S = q_GS* (0, 0, +g) q_GS.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace isense::pdr {

/// The five MTx units of Sec. 5.2.
enum class BodyUnit { kLeftFoot, kRightFoot, kLeftKnee, kRightKnee, kChest };
inline constexpr std::array<BodyUnit, 5> kBodyUnits = {BodyUnit::kLeftFoot, BodyUnit::kRightFoot,
                                                       BodyUnit::kLeftKnee, BodyUnit::kRightKnee,
                                                       BodyUnit::kChest};
/// "left_foot", "right_foot", "left_knee", "right_knee", "chest" (file stems too).
const char* to_string(BodyUnit unit);
std::optional<BodyUnit> body_unit_from_string(std::string_view name);

/// One unit's samples. time strictly increasing, not necessarily uniform.
struct UnitRecording {
  BodyUnit unit = BodyUnit::kChest;
  Eigen::VectorXd time;    ///< s
  Eigen::MatrixX3d accel;  ///< specific force, sensor frame, m/s²
  Eigen::MatrixX3d gyro;   ///< angular rate, sensor frame, rad/s
  Eigen::MatrixX3d mag;    ///< magnetic field, sensor frame (any unit); 0 rows when absent
  std::vector<Eigen::Quaterniond> orientation;  ///< q_GS per sample; empty when the device gives none

  std::size_t size() const { return static_cast<std::size_t>(time.size()); }
  bool has_orientation() const { return !orientation.empty(); }
  bool has_mag() const { return mag.rows() > 0; }
  /// Throws std::invalid_argument naming `what` and the first offending sample: sizes
  /// disagree, fewer than 2 samples, time not strictly increasing, a non-finite value,
  /// or a quaternion whose norm is off 1 by more than 1e-3.
  void Validate(const std::string& what) const;
};

struct Recording {
  std::vector<UnitRecording> units;
  const UnitRecording* find(BodyUnit unit) const;
  /// Throws std::invalid_argument "recording has no <unit> unit".
  const UnitRecording& at(BodyUnit unit) const;
  void Validate() const;  ///< each unit, and no unit twice
};

/// What the walker is doing (Sec. 5.3.2 and 5.4.1).
enum class Activity { kStanding, kWalking, kTurning, kStairs };
const char* to_string(Activity a);  ///< "standing", "walking", "turning", "stairs"
std::optional<Activity> activity_from_string(std::string_view name);

/// Simulation ground truth: the walker's position over time (on the floor, between the
/// feet) and activity.
struct Truth {
  Eigen::VectorXd time;                ///< s
  Eigen::MatrixX3d position;           ///< m, navigation frame
  std::vector<Activity> activity;      ///< per sample
  double path_length() const;          ///< length of the position polyline, m
  void Validate(const std::string& what) const;
};

}  // namespace isense::pdr
