#pragma once
/// Planned walks of the thesis experiments (Sec. 5.2, 5.4.1, 5.4.2) for the simulator:
/// a path of legs (walk, stairs, stand, turn in place) and the activity-switch maps.
/// Layouts and the reasons for them: docs/pdr_simulator.md.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "isense/pdr/recording.hpp"
#include "isense/pdr/switch_map.hpp"

namespace isense::pdr {

/// One leg of a planned path. Moving legs start where the previous leg ended.
struct Leg {
  /// kWalking / kStairs: move to `end` (straight) or along an arc; kStanding: stand still
  /// for duration_s; kTurning: turn in place by turn_rad.
  Activity activity = Activity::kWalking;
  Eigen::Vector3d end = Eigen::Vector3d::Zero();  ///< straight moves: end point; arcs: only end.z() is used
  /// Arc (helix when z changes) about this horizontal centre, sweeping arc_sweep_rad
  /// (+ = counter-clockwise, a left turn).
  std::optional<Eigen::Vector2d> arc_center;
  double arc_sweep_rad = 0;
  double duration_s = 0;  ///< standing
  double turn_rad = 0;    ///< turning in place, + = left
};

Leg walk_to(double x, double y, double z = 0);
Leg stairs_to(double x, double y, double z);
/// Arc about (cx, cy) by sweep_rad, ending at height z_end; activity kWalking or kStairs.
Leg arc_leg(double cx, double cy, double sweep_rad, double z_end, Activity activity = Activity::kWalking);
Leg stand_for(double seconds);
Leg turn_by(double radians);

/// A steady magnetic disturbance (steel in a wall, a column, railings): an extra field
/// of `field_ut` at `center`, fading as exp(−|p − c|²/(2 radius²)).
struct MagneticDisturbance {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius_m = 1;
  Eigen::Vector3d field_ut = Eigen::Vector3d::Zero();  ///< µT, navigation frame
};

struct Scenario {
  std::string name, description;
  /// The walker starts here facing +x (the alignment reset makes x the initial walking
  /// direction, Sec. 5.3.1), standing; the simulator adds SimulateOptions::standing_start_s.
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  std::vector<Leg> legs;
  SwitchMap map;        ///< the switch points of this experiment's path (Sec. 5.4)
  SwitchMap whole_map;  ///< sports hall: every shape's points (Tables 5.7–5.9); empty otherwise
  double nominal_length_m = 0;  ///< Table 5.1 (exp1–11) or the planned polyline length
  double stair_rise_m = 0.17;   ///< risers per flight = round(|Δz| / stair_rise_m)
  std::vector<MagneticDisturbance> magnetic_disturbances;
  /// Throws std::invalid_argument naming the scenario and leg: no legs, a non-finite or
  /// negative value, a zero-length move, an unknown leg activity; and validates the maps.
  void Validate() const;
};

/// "exp1".."exp11" (Sec. 5.2), "building3d" (Sec. 5.4.1, Table 5.10), "spiral-stairs"
/// (Sec. 5.4.2). core::OptionError("scenario", ...) for other names.
Scenario scenario_preset(std::string_view name);
std::vector<std::string> scenario_names();

/// Length of the planned path (straight legs and arcs, turns in place count 0).
double planned_length(const Scenario& scenario);

/// Sports hall (Fig. 5.3) layout used by exp5–exp11, one frame for all shapes.
inline constexpr double kHallCircleCenterX = 34.5, kHallCircleCenterY = 10.0, kHallCircleRadius = 1.8;
/// The whole-hall map: all rectangle and polygon corners as WT, all × marks as WS.
/// With circle_wt_points, also the 36 WT points 10° apart on the circle (Sec. 5.4: the
/// fix for experiment 9, Tables 5.8–5.9).
SwitchMap sports_hall_map(bool circle_wt_points = false);
/// Appends `count` WT points equally spaced on the circle (first at angle −90°, the
/// circle's start point), with Table 5.3's WT variance.
void add_circle_wt_points(SwitchMap& map, const Eigen::Vector2d& center, double radius, int count = 36);

}  // namespace isense::pdr
