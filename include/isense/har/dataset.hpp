#pragma once
/// The Daily and Sports Activities data set (thesis Sec. 4.2; UCI data set 256).
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace isense::har {

inline constexpr int kNumActivities = 19;
inline constexpr int kNumSubjects = 8;
inline constexpr int kSegmentsPerRecording = 60;
inline constexpr int kSamplesPerSegment = 125;  ///< 5 s at 25 Hz (Sec. 4.2)
inline constexpr int kNumChannels = 45;         ///< 5 units × 9 channels
inline constexpr double kSampleRateHz = 25.0;
inline constexpr int kNumUnits = 5;

/// Unit order in the files: torso, right arm, left arm, right leg, left leg.
inline constexpr std::array<const char*, kNumUnits> kUnitNames = {"T", "RA", "LA", "RL", "LL"};
/// Channel order inside a unit.
inline constexpr std::array<const char*, 9> kAxisNames = {
    "x-acc", "y-acc", "z-acc", "x-gyro", "y-gyro", "z-gyro", "x-mag", "y-mag", "z-mag"};
/// A1..A19 (UCI numbering, Sec. 4.2).
extern const std::array<const char*, kNumActivities> kActivityNames;

/// "T.x-acc" etc. for channel c in [0, 45).
std::string channel_name(int c);

using Segment = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>;  ///< 125 × 45

struct Dataset {
  std::vector<Segment> signals;     ///< each kSamplesPerSegment × kNumChannels
  std::vector<int> activity;        ///< 0-based (A1 = 0)
  std::vector<int> subject;         ///< 0-based (p1 = 0)
  std::vector<int> segment;         ///< 0-based (s01 = 0)
  std::vector<std::string> source;  ///< where each segment came from (path or archive!member)
  std::size_t size() const { return signals.size(); }
};

struct LoadOptions {
  std::vector<int> subjects;    ///< 0-based subset to keep; empty = all found
  std::vector<int> activities;  ///< 0-based subset to keep; empty = all found
};

/// Loads aNN/pK/sMM.txt from a directory, a .zip or .tar.xz/.tar archive (libarchive),
/// or a directory holding per-subject archives pK.tar.xz (../shared layout). A top-level
/// "data/" prefix inside an archive is accepted. Segments are sorted by (activity,
/// subject, segment). The result must be a complete grid: every activity found has every
/// subject found and every (activity, subject) the same segment numbers; otherwise
/// InputError names the first missing member. Each file must have exactly 125 rows of 45
/// finite numbers; errors name the file, line and column.
Dataset load_dataset(const std::filesystem::path& path, const LoadOptions& options = {});

/// Reads one segment file (125 × 45) or, for predict, any file with 45 columns and at
/// least one row.
Segment read_segment_file(const std::filesystem::path& path, bool require_125_rows = true);

/// The small real subset shipped in data/ (absolute path resolved at build time,
/// overridable with $ISENSE_DATA_DIR).
std::filesystem::path embedded_data_path();

/// The full data set in ../shared/data/daily-sports-activities if it can be found
/// ($ISENSE_DSA_DIR, or relative to the source tree); empty path when absent.
std::filesystem::path full_data_path();

}  // namespace isense::har
