#pragma once
/// Orientation q_GS for units whose device gave none (generic IMU logs), so that the
/// dead reckoning of Sec. 5.3.1 can rotate specific force into the navigation frame.
///
/// Filters (docs/pdr_io.md):
/// - kMadgwick: S. Madgwick, "An efficient orientation filter for inertial and
///   inertial/magnetic sensor arrays", 2010 (and Madgwick, Harrison, Vaidyanathan, ICORR
///   2011): gyro integration plus one normalised gradient-descent step of gain β per
///   sample on the accelerometer (and magnetometer, MARG) objective.
/// - kMahony: R. Mahony, T. Hamel, J.-M. Pflimlin, "Nonlinear complementary filters on
///   the special orthogonal group", IEEE TAC 2008 (explicit complementary filter):
///   the gyro rate corrected by Kp·e + Ki·∫e, e = a × â (+ m × m̂).
/// - kGyroOnly: strap-down gyro integration from the initial tilt; heading is the
///   integrated yaw (a single foot-mounted unit, no magnetometer trust).
///
/// All three integrate q̇ = ½ q ⊗ (0, ω) exactly over each step with the mean rate of its
/// two samples (exponential map), dt taken from the time stamps: jitter and gaps need no
/// resampling. The initial orientation comes from the first static samples: the
/// accelerometer gives roll and pitch, yaw is 0 — the navigation x axis is the initial
/// heading, as after the Xsens alignment reset (Sec. 5.2). With a magnetometer the filter
/// runs in the magnetic frame (x along the horizontal field) and the result is rotated
/// about z so that the reported yaw is still relative to the initial yaw.
#include <Eigen/Geometry>
#include <optional>
#include <string_view>
#include <vector>

#include "isense/pdr/recording.hpp"

namespace isense::pdr {

enum class AhrsMethod { kMadgwick, kMahony, kGyroOnly };
const char* to_string(AhrsMethod m);  ///< "madgwick", "mahony", "gyro"
std::optional<AhrsMethod> ahrs_method_from_string(std::string_view name);

struct AhrsOptions {
  AhrsMethod method = AhrsMethod::kMadgwick;
  /// Use the unit's magnetometer (MARG) when it has one; ignored by kGyroOnly.
  bool use_mag = true;
  /// Madgwick β, rad/s: his reference implementation's default 0.1 (the paper's
  /// β = √(3/4)·ω̃ for a gyro error ω̃; it used 0.041 for MARG).
  double beta = 0.1;
  /// Mahony gains, 1/s and 1/s²: Kp = 0.5, Ki = 0 as in the reference implementation.
  double mahony_kp = 0.5;
  double mahony_ki = 0.0;
  /// The accelerometer correction is skipped while ||a|/g − 1| exceeds this (strong
  /// motion says little about gravity); 0 = never skipped, as in the papers.
  double accel_rejection = 0.0;
  double gravity = 9.80665;  ///< m/s², for accel_rejection only
  /// Initial orientation: the mean accelerometer (and magnetometer) over the leading
  /// samples within init_window seconds while |ω| ≤ init_max_rate (at least the first).
  double init_window = 1.0;     ///< s
  double init_max_rate = 0.2;   ///< rad/s
  /// Overrides the initial orientation (q_GS at the first sample, in the reported frame).
  std::optional<Eigen::Quaterniond> initial;
  /// Throws core::OptionError naming the field.
  void Validate() const;
};

/// q_GS per sample of `unit` (its own orientation, if any, is not used). Throws
/// std::invalid_argument for an invalid unit (UnitRecording::Validate) and
/// core::OptionError for bad options.
std::vector<Eigen::Quaterniond> estimate_orientation(const UnitRecording& unit, const AhrsOptions& options = {});

/// Sets orientation of every unit that has none; units with device orientation are kept.
void fill_missing_orientation(Recording& recording, const AhrsOptions& options = {});

}  // namespace isense::pdr
