#pragma once
/// Maps of activity-switch locations (Sec. 5.3.3): each a Gaussian position per switch
/// type. JSON file format (docs/pdr.md):
///   {"dimension": 2, "start": [0, 0], "start_heading": 0, "switches": [
///      {"type": "WS", "mean": [16.5, 0], "covariance": [[0.01, 0], [0, 0.01]], "label": "x1"},
///      {"type": "WT", "mean": [66, 0], "variance": 0.04}, ...]}
/// "variance" is shorthand for variance·I; without either, Table 5.3's default for the type.
/// "start" (optional) is where the walk begins, μ_ξ(0) (default the origin); "start_heading"
/// (rad, default 0) the direction, in the map's frame, of the recording's navigation x axis
/// (after the alignment reset: the initial walking direction).
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace isense::pdr {

/// Walking-to-standing, walking-to-turning, walking-to/from-stairs, stairs-to-turning.
enum class SwitchType { kWS, kWT, kWZ, kST };
const char* to_string(SwitchType t);  ///< "WS", "WT", "WZ", "ST"
std::optional<SwitchType> switch_type_from_string(std::string_view name);
/// Table 5.3: P_ws = 0.01 I, P_wt = 0.04 I; WZ and ST (not in the table) as WT.
double default_switch_variance(SwitchType t);

struct SwitchLocation {
  SwitchType type = SwitchType::kWS;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  ///< z = 0 on 2-D maps
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  ///< on 2-D maps only the xy block is used
  std::string label;
};

struct SwitchMap {
  int dimension = 2;  ///< 2 or 3
  std::vector<SwitchLocation> locations;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  ///< μ_ξ(0)
  double start_heading = 0;                         ///< rad: map direction of the navigation x axis
  /// Throws std::invalid_argument: dimension not 2/3, non-finite values, a covariance
  /// (its dimension × dimension block) not symmetric positive definite.
  void Validate() const;
  /// Index of the location of `type` nearest to p (Eqs. 5.11–5.12), in the map's
  /// dimension; nullopt if the map has no location of that type.
  std::optional<std::size_t> nearest(SwitchType type, const Eigen::Vector3d& p) const;
};

/// Throws core::InputError naming the file and field for malformed JSON, an unknown
/// switch type, a wrong-sized mean/covariance, or a covariance that is not positive definite.
SwitchMap read_switch_map(const std::filesystem::path& path);
SwitchMap parse_switch_map(std::string_view json_text, const std::string& name);
/// Writes atomically (temporary file, then rename).
void write_switch_map(const std::filesystem::path& path, const SwitchMap& map);

}  // namespace isense::pdr
