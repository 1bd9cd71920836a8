#pragma once
/// Reading body-worn unit recordings (thesis Ch. 5) from CSV logs and Xsens MT Manager
/// ASCII exports, and writing the CSV the simulator and `isense pdr` exchange.
/// Formats, mapping syntax and conventions: docs/pdr_io.md.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "isense/pdr/recording.hpp"

namespace isense::pdr {

/// Header names of the columns to read, matched case-insensitively after trimming and
/// unquoting. A field left at its default also matches the usual aliases (time: t,
/// time_s, timestamp; ax: acc_x, Acc_X; gx: gyr_x; mx: mag_x; qw..qz: Quat_q0..q3;
/// roll/pitch/yaw: Euler_X/Y/Z), so Xsens exports and the simulator's CSV need no
/// mapping. A field set to another name must be in the header; an empty name disables an
/// optional column (mag, quaternion, Euler, time for an Xsens export).
struct ColumnMap {
  std::string time = "time";
  std::string ax = "ax", ay = "ay", az = "az";
  std::string gx = "gx", gy = "gy", gz = "gz";
  std::string mx = "mx", my = "my", mz = "mz";
  std::string qw = "qw", qx = "qx", qy = "qy", qz = "qz";
  std::string roll = "roll", pitch = "pitch", yaw = "yaw";
};

/// "key=Header,key=Header,..." with keys time, ax..az, gx..gz, mx..mz, qw..qz, roll,
/// pitch, yaw (case-insensitive; spaces around names trimmed); unnamed keys keep their
/// defaults. Throws core::OptionError("columns", ...) for an unknown or repeated key or a
/// pair without '='.
ColumnMap parse_column_map(std::string_view spec);

enum class AccelUnit { kMetersPerSecond2, kG };  ///< 1 g = 9.80665 m/s²
enum class RateUnit { kRadPerS, kDegPerS };
enum class AngleUnit { kRad, kDeg };
/// kEnuZUp: sensor and navigation frames z-up (ENU, NWU, the Xsens default) — read as is.
/// kNedZDown: both frames x forward/north, y right/east, z down; converted to z-up by the
/// half turn about x: vectors (x, y, z) → (x, −y, −z), quaternions (w, x, y, z) →
/// (w, x, −y, −z) (= q_F q q_F*, q_F = (0, 1, 0, 0)), Euler (φ, θ, ψ) → (φ, −θ, −ψ).
enum class Frame { kEnuZUp, kNedZDown };

struct UnitReadOptions {
  ColumnMap columns;
  AccelUnit accel = AccelUnit::kMetersPerSecond2;
  RateUnit rate = RateUnit::kRadPerS;
  /// Unit of roll/pitch/yaw columns; default rad, degrees for an Xsens export (MT Manager
  /// writes Euler angles in degrees).
  std::optional<AngleUnit> angle;
  /// Default z-up, or what an Xsens export's "// Coordinate system: NED" line declares;
  /// a given frame that contradicts the file's line is used, with a warning.
  std::optional<Frame> frame;
  double time_scale = 1.0;  ///< seconds per time-column unit (1e-3 for ms)
  /// Non-fatal findings (time gaps over 3 median steps, a frame conflict); none if unset.
  std::function<void(const std::string&)> warning;
  /// Throws core::OptionError naming the field.
  void Validate() const;
};

/// Steps longer than `factor` × the median time step (each one is a gap in the record).
std::size_t count_time_gaps(const Eigen::VectorXd& time, double factor = 3.0);

/// Reads one unit from a ',', ';' or tab separated file with a header line ('#' and '//'
/// comment lines and blank lines skipped; other columns ignored). Time: the time column
/// × time_scale, as given (not resampled); without one, an Xsens export's SampleTimeFine
/// (10 kHz, wrapping), else PacketCounter (wrapping) or row index over the header's
/// "Update Rate"/"Sample rate". Orientation: four quaternion columns (w, x, y, z),
/// normalised, else roll/pitch/yaw (from_euler_zyx), else none. Mag: three columns or none.
///
/// core::InputError naming file, line and column: no header, a missing required column
/// (ax..gz; time outside Xsens exports), a mapped column not in the header, an incomplete
/// quaternion/Euler/mag group, a ragged row, an empty/non-numeric/NaN/infinite value,
/// time not strictly increasing (duplicates included; nothing is sorted), a quaternion
/// norm off 1 by more than 1e-3, fewer than 2 samples.
UnitRecording read_unit_csv(const std::filesystem::path& path, BodyUnit unit, const UnitReadOptions& options = {});

/// Reads <unit>.csv or <unit>.txt for each of left_foot, right_foot, left_knee,
/// right_knee, chest present in `dir` (at least one; both extensions for one unit is an
/// error). core::InputError naming dir otherwise.
Recording read_recording_dir(const std::filesystem::path& dir, const UnitReadOptions& options = {});

/// Writes "time,ax,ay,az,gx,gy,gz[,mx,my,mz][,qw,qx,qy,qz]" with {:.9g} values,
/// atomically; read_unit_csv with default options reads it back. Throws
/// std::invalid_argument for an invalid unit.
void write_unit_csv(const std::filesystem::path& path, const UnitRecording& unit);

}  // namespace isense::pdr
