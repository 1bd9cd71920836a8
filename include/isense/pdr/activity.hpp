#pragma once
/// The rule-based activity classifier of Sec. 5.3.2 and the activity switches that drive
/// the position updates (WS, WT; WZ and ST in 3-D, Sec. 5.4).
#include <cstdint>
#include <vector>

#include "isense/pdr/dead_reckoning.hpp"
#include "isense/pdr/recording.hpp"
#include "isense/pdr/switch_map.hpp"

namespace isense::pdr {

struct ActivityOptions {
  double turn_window_s = 1.0;  ///< the heading's first-order difference over 1 s (Sec. 5.3.2)
  /// |ψ(t + ½) − ψ(t − ½)| above this is turning. Not given in the thesis: 40°, below a
  /// corner's 90° and above the sway left after smoothing; the 3.6 m circle at walking
  /// speed (≈ 40°/s) straddles it, as the thesis's circle experiments did (Sec. 5.4).
  double turn_threshold_rad = 0.7;
  bool causal = false;          ///< ψ(t) − ψ(t − 1 s) instead of the centred difference
  double median_window_s = 0.31;  ///< majority filter of the labels (the rules' "filtered" output)
  /// One foot only: standing when its stance lasts at least this long (both-feet AND otherwise).
  double single_foot_standing_s = 1.0;
  double stairs_persistence_s = 3.0;  ///< a WZ switch needs the new activity to last 3 s (Sec. 5.4.1)
  /// A standing episode shorter than this is no stop (no WS switch) but a pause of the
  /// walk, e.g. the moment before turning back; it takes the label of what follows it if
  /// that is turning, else of what precedes it. The thesis's subjects stopped for seconds.
  double min_standing_s = 1.0;
  /// Date a WT or ST switch at the middle of its turning episode rather than its first
  /// sample: a walker rounding a corner is nearest to the corner there, and a turn in
  /// place is at the same spot either way. The online output then sees the update when
  /// the turn is half done (the thesis dates it at the detection).
  bool date_turns_mid_episode = true;
  void Validate() const;
};

struct SwitchEvent {
  std::size_t index = 0;  ///< first sample of the new activity (turns: see date_turns_mid_episode)
  double time = 0;
  SwitchType type = SwitchType::kWS;
  Activity from = Activity::kWalking, to = Activity::kStanding;
};

struct ActivityTrack {
  std::vector<Activity> activity;      ///< per sample of dr.time, after the majority filter
  std::vector<SwitchEvent> switches;   ///< in time order
};

/// Rules in order: turning, standing (both feet stationary), stairs (if `stairs` is given,
/// one flag per sample of dr.time), walking. Switches: walking→standing WS,
/// walking→turning WT, stairs→turning ST, walking↔stairs WZ (persistence rule).
ActivityTrack recognize_activities(const DeadReckoning& dr, const ActivityOptions& options = {},
                                   const std::vector<std::uint8_t>* stairs = nullptr);

}  // namespace isense::pdr
