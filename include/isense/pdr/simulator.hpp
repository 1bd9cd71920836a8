#pragma once
/// Simulated body-worn recordings for Chapter 5: a walker with a realistic gait follows a
/// planned path (scenario.hpp) wearing the five MTx units of Sec. 5.2; every unit's
/// specific force, angular rate, magnetic field and orientation quaternion are exact
/// derivatives of one analytic motion, then sensor and mounting errors are added.
/// Model and defaults: docs/pdr_simulator.md.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "isense/pdr/recording.hpp"
#include "isense/pdr/scenario.hpp"
#include "isense/pdr/switch_map.hpp"

namespace isense::pdr {

/// A walker: Table 5.2's profile plus gait "style".
struct Subject {
  std::string name = "custom";
  char gender = 'm';
  int age = 30;
  double height_m = 1.75, weight_kg = 70;
  double step_length_m = 0.726;      ///< ≈ 0.415 × height (men; 0.413 women), the pedometer rule
  double cadence_hz = 1.92;          ///< steps/s on level ground (typical 1.8–2.0)
  double stairs_cadence_hz = 1.6;    ///< steps/s on stairs (one tread per step)
  double stance_fraction = 0.6;      ///< of the gait cycle (Fig. 5.6: about 60 %)
  double step_width_m = 0.18;        ///< lateral distance between the feet's tracks
  double foot_lift_m = 0.10;         ///< swing clearance of the foot unit
  double toe_off_pitch_rad = 0.6;    ///< foot plantar-flexion at toe-off
  double heel_strike_pitch_rad = 0.3;  ///< foot dorsi-flexion before heel strike
  double heel_off_s = 0.15;          ///< foot rotation before lift-off (unit still at rest)
  double foot_flat_s = 0.08;         ///< foot rotation after touch-down
  double toe_out_rad = 0.1;          ///< feet point outwards from the walking direction
  double chest_sway_rad = 0.05;      ///< heading ripple amplitude (Fig. 5.7)
  double chest_bounce_m = 0.025;     ///< vertical chest excursion per step
  double chest_looseness = 1;        ///< scales the chest-unit dislocation (clothing)
  /// Chance per stance of a brief foot roll with |ω| above Ω_T = 1 rad/s (a style that
  /// defeats a fixed threshold, Sec. 5.3.1).
  double stance_wobble_probability = 0;
  bool leads_with_left = true;       ///< first step of a walk (Fig. 5.7: left)
  /// Throws core::OptionError naming the field.
  void Validate() const;
};

/// "S1".."S8" from Table 5.2 (case-insensitive); core::OptionError("subject", ...) otherwise.
Subject subject_preset(std::string_view name);
std::vector<std::string> subject_names();

/// Scale factors (0 switches a source off) and magnitudes of the error sources.
struct SensorErrorOptions {
  bool enabled = true;  ///< false: perfect sensors, no dislocation, no disturbance, no wobble
  double sensor_noise = 1;  ///< × the imu presets' noise (Tables 3.6–3.7, imu::mtx_preset)
  double sensor_bias = 1;   ///< × turn-on biases drawn at the size of Tables 3.2–3.3's static values
  bool quantization = true;  ///< 16-bit A/D through Table 3.1's calibration (±5 g / ±18 g saturation)
  double chest_dislocation = 1;  ///< × chest heading offset (Sec. 5.3.1: "most dominant cause of error")
  double chest_settle_deg = 3.0;     ///< σ of the offset the unit settles into as walking starts (Table 5.4's level)
  double chest_drift_deg_per_sqrt_min = 3.5;  ///< random-walk drift of that offset (sets the hall loops near Table 5.4)
  double chest_steps_per_min = 0.3;  ///< sudden slips of the chest unit
  double chest_step_deg = 2.0;       ///< σ of a slip
  double foot_misalignment = 1;  ///< × toe-out + mounting yaw of the foot units (2° σ)
  double orientation_filter = 1;  ///< × MTx Kalman output error (Xsens: 0.5° tilt, 1° heading static)
  double filter_lag_s = 0.005;    ///< dynamic error = lag × ω (Xsens: 2° RMS dynamic)
  double heading_scale_error = 0.01;  ///< σ of the relative error of the reported heading change (gyro scale residual)
  double magnetic_disturbance = 1;  ///< × the scenario's disturbance fields
  double magnetic_heading_gain = 0.5;  ///< fraction of the magnetic heading error the filter passes on
  double threshold_style = 1;     ///< × Subject::stance_wobble_probability
  void Validate() const;          ///< throws core::OptionError naming the field
};

struct SimulateOptions {
  double rate_hz = 100;             ///< Ch. 5 gives none; the Ch. 3 MTx recordings' 100 Hz (Ch. 4's data: 25 Hz)
  std::uint64_t seed = 20110701;
  SensorErrorOptions errors;
  double standing_start_s = 5;      ///< Sec. 5.4.1: stands still at the start (g estimated)
  double corner_blend_m = 0.6;      ///< path rounding at corners (keeps Table 5.1's lengths within 1 %)
  double heading_blend_m = 1.6;     ///< path length over which the torso turns at a corner (≈ 1 s)
  double gravity = 9.81;            ///< m/s²
  double earth_field_ut = 45;       ///< |m|, along +x with the dip below
  double earth_dip_rad = 1.0471975511965976;  ///< 60°
  void Validate() const;            ///< throws core::OptionError naming the field
};

struct Simulation {
  Recording recording;  ///< left_foot, right_foot, left_knee, right_knee, chest
  Truth truth;          ///< body point on the floor between the feet
  SwitchMap map, whole_map;
  Scenario scenario;
  Subject subject;
  Eigen::VectorXd heading;  ///< true body heading, rad, unwrapped (chest without sway/dislocation)
  std::vector<std::uint8_t> left_stance, right_stance;  ///< 1 while the foot unit is at rest (ZUPT truth)
  std::vector<Eigen::MatrixX3d> unit_position;  ///< per recording.units entry, navigation frame, m
  double duration_s = 0;
};

/// Deterministic for (scenario, subject, options); the subject and scenario names enter
/// the seed, so subjects and experiments draw different errors. Throws the Validate errors.
Simulation simulate_walk(const Scenario& scenario, const Subject& subject, const SimulateOptions& options = {});

/// Writes <unit>.csv (time,ax,ay,az,gx,gy,gz,mx,my,mz,qw,qx,qy,qz; s, m/s², rad/s, µT),
/// truth.csv (time,x,y,z,activity), map.json and, when non-empty, whole_map.json into
/// dir (created), each atomically.
void write_simulation(const std::filesystem::path& dir, const Simulation& simulation);

}  // namespace isense::pdr
