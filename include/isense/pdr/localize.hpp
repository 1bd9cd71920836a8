#pragma once
/// The whole of Sec. 5.3 on one recording: orientation (device or AHRS), ZUPT dead
/// reckoning, activity recognition (rules, and the stairs k-NN for maps with WZ
/// switches), and the forward–backward smoother on a switch map.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "isense/pdr/activity.hpp"
#include "isense/pdr/ahrs.hpp"
#include "isense/pdr/dead_reckoning.hpp"
#include "isense/pdr/smoother.hpp"
#include "isense/pdr/stairs.hpp"
#include "isense/pdr/switch_map.hpp"

namespace isense::pdr {

struct LocalizeOptions {
  DeadReckoningOptions dead_reckoning;
  ActivityOptions activity;
  SmootherOptions smoother;  ///< its initial_position is replaced by the map's start
  AhrsOptions ahrs;          ///< for units without device orientation
  bool updates = true;       ///< false: ZUPT only (smoothed = causal = dead reckoning)
  /// Stairs recognition (needs both knee units); null: no stairs activity.
  const StairsClassifier* stairs = nullptr;
  /// Stairs from the distance foot's ZUPT height instead (stairs_from_height; beyond the
  /// thesis, which used the k-NN). Takes precedence over `stairs`.
  bool stairs_from_height = false;
  /// Sec. 5.4.1: while the activity is not stairs, the prediction keeps z constant.
  bool no_z_while_walking = true;
};

struct Localization {
  int dimension = 2;
  Eigen::VectorXd time;          ///< the distance foot's time base
  DeadReckoning dead_reckoning;
  ActivityTrack activities;
  std::vector<std::uint8_t> stairs;  ///< per sample (empty without a stairs classifier)
  SmootherResult smoother;
  Eigen::MatrixX3d zupt;         ///< Eq. (5.3)/(5.15): ZUPT only
  Eigen::MatrixX3d causal;       ///< online output with updates
  Eigen::MatrixX3d smoothed;     ///< forward–backward output with updates
  std::vector<BodyUnit> orientation_estimated;  ///< units whose quaternions came from the AHRS filter
};

/// Throws std::invalid_argument for a recording without a usable foot unit or an
/// invalid map, core::OptionError for bad options.
/// The recording is copied only when some unit needs its orientation estimated.
Localization localize(const Recording& recording, const SwitchMap& map, const LocalizeOptions& options = {});

}  // namespace isense::pdr
