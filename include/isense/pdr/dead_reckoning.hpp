#pragma once
/// ZUPT dead reckoning, Sec. 5.3.1 (Fig. 5.5): the foot unit's specific force rotated into
/// the navigation frame by its quaternion (Eq. 5.1), gravity removed, integrated with
/// zero-velocity resets into the distance d(k) and height d_z(k); the heading ψ(k) the
/// yaw (Eq. A.10) of the chest unit (or of the foot), smoothed between rising edges of
/// the stance indicator (Fig. 5.7); the path by Eq. (5.3) / (5.15).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "isense/pdr/recording.hpp"
#include "isense/pdr/stance.hpp"

namespace isense::pdr {

enum class HeadingSource {
  kChest,  ///< the chest unit's yaw (the thesis: the chest is the steadiest reference)
  kFoot,   ///< the distance foot's yaw: a single foot-mounted unit suffices
};

struct DeadReckoningOptions {
  StanceOptions stance;
  /// Foot whose ZUPT gives d(k); default the right foot (Fig. 5.7), else the left.
  std::optional<BodyUnit> distance_foot;
  /// kChest falls back to kFoot when the recording has no chest unit.
  HeadingSource heading = HeadingSource::kChest;
  bool smooth_heading = true;  ///< remove the chest sway (Fig. 5.7); false: raw yaw
  /// true: the thesis's mean between rising edges of I_step (piecewise constant per
  /// stride); false: a moving mean over one stride centred on each sample, which cancels
  /// the same sway without quantizing turns to stride steps (beyond the thesis).
  bool heading_step_mean = true;
  /// g (m/s²); by default the mean navigation-frame z specific force over the initial
  /// standing (Sec. 5.4.1), at most `gravity_window_s`; 9.81 if the walk starts moving.
  std::optional<double> gravity;
  double gravity_window_s = 5.0;
  void Validate() const;
};

struct DeadReckoning {
  BodyUnit distance_unit = BodyUnit::kRightFoot;
  BodyUnit heading_unit = BodyUnit::kChest;
  Eigen::VectorXd time;         ///< the distance foot's time stamps (s): every output's time base
  Eigen::VectorXd d, dz;        ///< cumulative horizontal distance and height change, m
  Eigen::VectorXd heading_raw;  ///< ψ before smoothing, rad, unwrapped
  Eigen::VectorXd heading;      ///< ψ(k), rad, unwrapped
  std::vector<std::uint8_t> stance;        ///< I_step of the distance foot
  std::vector<std::uint8_t> stance_other;  ///< the other foot's, on `time` (empty without it)
  Eigen::MatrixX3d increments;  ///< u(k) = (Δd(k) cos ψ(k), Δd(k) sin ψ(k), Δd_z(k)), Δ·(k) = ·(k+1) − ·(k); last row 0
  Eigen::MatrixX3d path;        ///< Eq. (5.15) from the origin (2-D users read x, y)
  double gravity = 9.81;
  bool gravity_estimated = false;
};

/// Needs a foot unit with orientation (fill missing ones with pdr/ahrs.hpp first). Throws
/// std::invalid_argument naming the missing unit or the bad recording.
DeadReckoning dead_reckon(const Recording& recording, const DeadReckoningOptions& options = {});

/// ψ replaced by its mean over each interval between consecutive rising edges (0→1) of
/// `stance`, and from the last edge to the end; samples before the first edge unchanged.
Eigen::VectorXd smooth_heading_between_steps(const Eigen::VectorXd& heading, const std::vector<std::uint8_t>& stance);

/// ψ averaged over a window of one stride (the interval between the rising edges that
/// contain the sample) centred on each sample; before the first edge unchanged.
Eigen::VectorXd stride_moving_mean(const Eigen::VectorXd& heading, const std::vector<std::uint8_t>& stance);

/// Values of (t, v) at times `at` by linear interpolation, held constant outside.
Eigen::VectorXd interpolate(const Eigen::VectorXd& t, const Eigen::VectorXd& v, const Eigen::VectorXd& at);

}  // namespace isense::pdr
