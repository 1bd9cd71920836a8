#include "isense/pdr/localize.hpp"

#include <stdexcept>

namespace isense::pdr {

Localization localize(Recording recording, const SwitchMap& map, const LocalizeOptions& o) {
  recording.Validate();
  map.Validate();
  Localization out;
  out.dimension = map.dimension;
  for (const UnitRecording& u : recording.units)
    if (!u.has_orientation()) out.orientation_estimated.push_back(u.unit);
  fill_missing_orientation(recording, o.ahrs);
  out.dead_reckoning = dead_reckon(recording, o.dead_reckoning);
  const DeadReckoning& dr = out.dead_reckoning;
  out.time = dr.time;
  if (o.stairs) out.stairs = o.stairs->classify(recording, dr.time);
  out.activities = recognize_activities(dr, o.activity, o.stairs ? &out.stairs : nullptr);
  out.zupt = dr.path;
  Eigen::MatrixX3d u = dr.increments;
  if (map.dimension == 3 && o.no_z_while_walking)
    for (Eigen::Index k = 0; k < u.rows(); ++k)
      if (out.activities.activity[static_cast<std::size_t>(k)] != Activity::kStairs) u(k, 2) = 0.0;
  if (map.dimension == 2) u.col(2).setZero();
  out.smoother = smooth_path(u, dr.heading, o.updates ? out.activities.switches : std::vector<SwitchEvent>{}, map, o.smoother);
  out.causal = out.smoother.causal;
  out.smoothed = out.smoother.smoothed;
  if (map.dimension == 2) out.zupt.col(2).setZero();
  return out;
}

}  // namespace isense::pdr
