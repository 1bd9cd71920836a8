#include "isense/pdr/localize.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

namespace isense::pdr {

Localization localize(const Recording& input, const SwitchMap& map, const LocalizeOptions& o) {
  input.Validate();
  map.Validate();
  Localization out;
  out.dimension = map.dimension;
  for (const UnitRecording& u : input.units)
    if (!u.has_orientation()) out.orientation_estimated.push_back(u.unit);
  std::optional<Recording> filled;  // a copy only when the AHRS filter has work to do
  if (!out.orientation_estimated.empty()) {
    filled = input;
    fill_missing_orientation(*filled, o.ahrs);
  }
  const Recording& recording = filled ? *filled : input;
  out.dead_reckoning = dead_reckon(recording, o.dead_reckoning);
  const DeadReckoning& dr = out.dead_reckoning;
  out.time = dr.time;
  if (o.stairs_from_height) out.stairs = stairs_from_height(dr.time, dr.dz);
  else if (o.stairs) out.stairs = o.stairs->classify(recording, dr.time);
  out.activities = recognize_activities(dr, o.activity, out.stairs.empty() ? nullptr : &out.stairs);
  // The recording's navigation frame placed on the map: rotated by the map's start
  // heading, translated to its start (μ_ξ(0)).
  const double h0 = map.start_heading;
  Eigen::Matrix3d r0 = Eigen::Matrix3d::Identity();
  r0.topLeftCorner<2, 2>() << std::cos(h0), -std::sin(h0), std::sin(h0), std::cos(h0);
  out.zupt = (dr.path * r0.transpose()).rowwise() + map.start.transpose();
  Eigen::MatrixX3d u = dr.increments * r0.transpose();
  const Eigen::VectorXd heading = dr.heading.array() + h0;
  // Sec. 5.4.1: no z change while walking. Keyed to the stairs detector itself, not the
  // activity label: turning outranks stairs in the rules, and a turn on stairs still climbs.
  if (map.dimension == 3 && o.no_z_while_walking)
    for (Eigen::Index k = 0; k < u.rows(); ++k)
      if (out.stairs.empty() || !out.stairs[static_cast<std::size_t>(k)]) u(k, 2) = 0.0;
  if (map.dimension == 2) u.col(2).setZero();
  SmootherOptions so = o.smoother;
  so.initial_position = map.start;
  out.smoother = smooth_path(u, heading, o.updates ? out.activities.switches : std::vector<SwitchEvent>{}, map, so);
  out.causal = out.smoother.causal;
  out.smoothed = out.smoother.smoothed;
  if (map.dimension == 2) out.zupt.col(2).setZero();
  return out;
}

}  // namespace isense::pdr
