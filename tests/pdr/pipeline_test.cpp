// Known answers for the pieces of the Ch. 5 pipeline: stance detection, heading smoothing,
// activity switches, the forward–backward smoother and its combination rule, path errors,
// and the switch-map parser's errors.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "isense/core/error.hpp"
#include "isense/pdr/activity.hpp"
#include "isense/pdr/localize.hpp"
#include "isense/pdr/simulator.hpp"
#include "isense/pdr/dead_reckoning.hpp"
#include "isense/pdr/path_error.hpp"
#include "isense/pdr/smoother.hpp"
#include "isense/pdr/stance.hpp"
#include "isense/pdr/switch_map.hpp"

namespace isense::pdr {
namespace {

constexpr double kPi = std::numbers::pi;

/// A foot at 100 Hz: stance (|ω| = 0.2 rad/s) for `stance_s`, swing (|ω| up to 5 rad/s,
/// with a 1-sample dip below Ω_T mid-swing the median filter must remove) for `swing_s`.
UnitRecording synthetic_foot(int steps, double stance_s, double swing_s, std::vector<std::pair<int, int>>* stances) {
  UnitRecording u;
  u.unit = BodyUnit::kRightFoot;
  const int ns = static_cast<int>(std::lround(stance_s * 100)), nw = static_cast<int>(std::lround(swing_s * 100));
  const int n = steps * (ns + nw) + ns;
  u.time = Eigen::VectorXd::LinSpaced(n, 0, (n - 1) / 100.0);
  u.accel = Eigen::MatrixX3d::Zero(n, 3);
  u.accel.col(2).setConstant(9.81);
  u.gyro = Eigen::MatrixX3d::Zero(n, 3);
  int k = 0;
  for (int s = 0; s <= steps; ++s) {
    if (stances) stances->push_back({k, k + ns - 1});
    for (int i = 0; i < ns; ++i, ++k) u.gyro(k, 1) = 0.2;
    if (s == steps) break;
    for (int i = 0; i < nw; ++i, ++k) u.gyro(k, 1) = i == nw / 2 ? 0.5 : 5.0 * std::sin(kPi * (i + 0.5) / nw) + 1.2;
  }
  return u;
}

TEST(Stance, AngularRateDetectorFindsEveryStance) {
  std::vector<std::pair<int, int>> truth;
  const UnitRecording foot = synthetic_foot(12, 0.6, 0.45, &truth);
  const auto s = detect_stance(foot);
  // Every stance interval is detected (allowing the median filter's edge effects of half
  // a window) and no swing sample is stance.
  int found = 0;
  for (const auto& [a, b] : truth) {
    bool all = true;
    for (int k = a + 5; k <= b - 5; ++k) all = all && s[static_cast<std::size_t>(k)];
    found += all;
  }
  EXPECT_EQ(found, static_cast<int>(truth.size()));
  for (std::size_t i = 0; i + 1 < truth.size(); ++i)
    for (int k = truth[i].second + 6; k < truth[i + 1].first - 5; ++k) EXPECT_EQ(s[static_cast<std::size_t>(k)], 0) << k;
  // SHOE on the same foot (its specific force is g throughout, so ω decides): the stance
  // statistic 0.2²/σ_ω² ≈ 1.3e4 is below γ = 3e5, a 1.2 rad/s swing sample's ≈ 4.7e5 above.
  StanceOptions shoe;
  shoe.detector = StanceDetector::kShoe;
  EXPECT_EQ(detect_stance(foot, shoe), s);
}

TEST(Stance, MedianFilterRemovesIsolatedFlips) {
  const std::vector<std::uint8_t> x = {1, 1, 1, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0};
  const auto y = median_filter(x, 3);
  EXPECT_EQ(y, (std::vector<std::uint8_t>{1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_THROW(median_filter(x, 4), core::OptionError);
}

TEST(Heading, MeanBetweenRisingEdges) {
  Eigen::VectorXd psi(10);
  psi << 5, 5, 1, 2, 3, 4, 10, 20, 30, 40;
  const std::vector<std::uint8_t> st = {0, 0, 1, 1, 0, 0, 1, 0, 0, 0};
  const Eigen::VectorXd out = smooth_heading_between_steps(psi, st);
  Eigen::VectorXd want(10);
  want << 5, 5, 2.5, 2.5, 2.5, 2.5, 25, 25, 25, 25;
  EXPECT_EQ(out, want);
}

TEST(Heading, StrideMovingMeanCancelsSwayWithoutSteps) {
  // Sway of one cycle per stride (100 samples) on a ramp: the centred one-stride mean
  // returns the ramp (a linear trend is unchanged by a symmetric mean), the step mean a staircase.
  const int n = 1000;
  Eigen::VectorXd psi(n);
  std::vector<std::uint8_t> st(n, 0);
  for (int k = 0; k < n; ++k) {
    psi[k] = 0.001 * k + 0.05 * std::sin(2 * kPi * k / 100.0);
    st[static_cast<std::size_t>(k)] = k % 100 < 60;  // rising edges every 100 samples
  }
  const Eigen::VectorXd m = stride_moving_mean(psi, st);
  for (int k = 100; k < 900; ++k) EXPECT_NEAR(m[k], 0.001 * (k - 0.5), 1e-9) << k;
  const Eigen::VectorXd s = smooth_heading_between_steps(psi, st);
  EXPECT_NEAR(s[150] - s[100], 0.0, 1e-12);  // constant within a stride
}

/// A dead-reckoning record straight along x at 1 m/s with a heading sequence.
DeadReckoning straight(const Eigen::VectorXd& heading, const std::vector<std::uint8_t>& moving) {
  DeadReckoning dr;
  const Eigen::Index n = heading.size();
  dr.time = Eigen::VectorXd::LinSpaced(n, 0, (n - 1) / 100.0);
  dr.heading = dr.heading_raw = heading;
  dr.stance.assign(static_cast<std::size_t>(n), 0);
  dr.stance_other.assign(static_cast<std::size_t>(n), 0);
  for (Eigen::Index k = 0; k < n; ++k)
    if (!moving[static_cast<std::size_t>(k)]) dr.stance[static_cast<std::size_t>(k)] = dr.stance_other[static_cast<std::size_t>(k)] = 1;
  dr.increments = Eigen::MatrixX3d::Zero(n, 3);
  for (Eigen::Index k = 0; k + 1 < n; ++k)
    if (moving[static_cast<std::size_t>(k)]) dr.increments.row(k) << 0.01 * std::cos(heading[k]), 0.01 * std::sin(heading[k]), 0;
  return dr;
}

TEST(Activity, WalkTurnStandGiveWtThenWs) {
  // 10 s walking, a 90° turn over 1 s, 5 s walking, 3 s standing.
  const int n = 1900;
  Eigen::VectorXd psi = Eigen::VectorXd::Zero(n);
  std::vector<std::uint8_t> moving(n, 1);
  for (int k = 1000; k < n; ++k) psi[k] = k < 1100 ? (k - 1000) / 100.0 * kPi / 2 : kPi / 2;
  for (int k = 1600; k < n; ++k) moving[static_cast<std::size_t>(k)] = 0;
  const ActivityTrack t = recognize_activities(straight(psi, moving));
  ASSERT_EQ(t.switches.size(), 2u);
  EXPECT_EQ(t.switches[0].type, SwitchType::kWT);
  // The turning episode runs from 9.95 s (the centred 1-s difference passes 40° 0.44 s
  // into the turn and dates it 0.5 s earlier) to about 11.05 s; the switch is dated mid-turn.
  EXPECT_NEAR(t.switches[0].time, 10.5, 0.1);
  EXPECT_EQ(t.switches[1].type, SwitchType::kWS);
  EXPECT_NEAR(t.switches[1].time, 16.0, 0.05);
  ActivityOptions at_start;
  at_start.date_turns_mid_episode = false;
  EXPECT_NEAR(recognize_activities(straight(psi, moving), at_start).switches[0].time, 10.0, 0.1);
}

TEST(Activity, StairsFlickerShorterThanThreeSecondsIsNoSwitch) {
  const int n = 3000;
  std::vector<std::uint8_t> moving(n, 1), stairs(n, 0);
  for (int k = 1000; k < 2500; ++k) stairs[static_cast<std::size_t>(k)] = 1;
  for (int k = 1500; k < 1600; ++k) stairs[static_cast<std::size_t>(k)] = 0;  // 1-s "walking" blip on the stairs
  const ActivityTrack t = recognize_activities(straight(Eigen::VectorXd::Zero(n), moving), {}, &stairs);
  ASSERT_EQ(t.switches.size(), 2u);
  EXPECT_EQ(t.switches[0].type, SwitchType::kWZ);
  EXPECT_NEAR(t.switches[0].time, 10.0, 0.2);
  EXPECT_EQ(t.switches[1].type, SwitchType::kWZ);
  EXPECT_NEAR(t.switches[1].time, 25.0, 0.2);
}

TEST(Combination, EqualsEquationsB10B11AndShrinksCovariance) {
  Eigen::Vector2d x1(1.0, 2.0), x2(1.5, 1.0);
  Eigen::Matrix2d s1, s2;
  s1 << 0.5, 0.1, 0.1, 0.3;
  s2 << 0.2, -0.05, -0.05, 0.6;
  const auto [x, s] = combine_estimates(x1, s1, x2, s2);
  // B.8: W1 = Σ2 (Σ1 + Σ2)⁻¹, x = W1 x1 + (I − W1) x2; Σ = W1 Σ1 W1ᵀ + W2 Σ2 W2ᵀ for uncorrelated errors.
  const Eigen::Matrix2d w1 = s2 * (s1 + s2).inverse(), w2 = Eigen::Matrix2d::Identity() - w1;
  EXPECT_LE((x - (w1 * x1 + w2 * x2)).norm(), 1e-12);
  EXPECT_LE((s - (w1 * s1 * w1.transpose() + w2 * s2 * w2.transpose())).norm(), 1e-12);
  // Smaller than either: Σ1 − Σ and Σ2 − Σ positive definite.
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(s1 - s).eigenvalues().minCoeff(), 0);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(s2 - s).eigenvalues().minCoeff(), 0);
}

TEST(Smoother, SwitchAtMapLocationPullsThePathOntoIt) {
  // True walk: 20 m along x, then stand at (20, 0), a WS location. The dead reckoning has a
  // 5° heading error: 1.74 m off at the end.
  const int n = 2001;
  const double err = 5.0 * kPi / 180;
  Eigen::MatrixX3d u = Eigen::MatrixX3d::Zero(n, 3);
  Eigen::VectorXd psi = Eigen::VectorXd::Constant(n, err);
  for (int k = 0; k + 1 < n; ++k) u.row(k) << 0.01 * std::cos(err), 0.01 * std::sin(err), 0;
  SwitchMap map;
  map.locations.push_back({SwitchType::kWS, Eigen::Vector3d(20, 0, 0), Eigen::Matrix3d::Identity() * 0.01, "end"});
  map.locations.push_back({SwitchType::kWS, Eigen::Vector3d(10, 5, 0), Eigen::Matrix3d::Identity() * 0.01, "decoy"});
  const std::vector<SwitchEvent> sw = {{2000, 20.0, SwitchType::kWS, Activity::kWalking, Activity::kStanding}};
  const SmootherResult r = smooth_path(u, psi, sw, map);
  ASSERT_EQ(r.updates.size(), 1u);
  EXPECT_EQ(r.updates[0].location, 0u);
  EXPECT_LE((r.smoothed.row(n - 1) - Eigen::RowVector3d(20, 0, 0)).norm(), 1e-12);
  EXPECT_GT((r.causal.row(n - 2) - Eigen::RowVector3d(20, 0, 0)).norm(), 1.5);  // forward drifted
  // Every smoothed point lies closer to the true line than the forward one, and the middle
  // is pulled most of the way back.
  for (int k = 100; k < n; k += 100) EXPECT_LT(std::abs(r.smoothed(k, 1)), std::abs(r.causal(k - 1, 1)) + 1e-12) << k;
  EXPECT_LT(std::abs(r.smoothed(1000, 1)), 0.25 * std::abs(r.causal(1000, 1)));
  // Without switches the smoothed path is the dead-reckoning path.
  const SmootherResult none = smooth_path(u, psi, {}, map);
  EXPECT_LE((none.smoothed - none.causal).norm(), 0.0);
  EXPECT_EQ(none.updates.size(), 0u);
}

TEST(Smoother, SwitchWithoutLocationOfItsTypeIsSkipped) {
  SwitchMap map;
  map.locations.push_back({SwitchType::kWT, Eigen::Vector3d(1, 0, 0), Eigen::Matrix3d::Identity() * 0.04, ""});
  const Eigen::MatrixX3d u = Eigen::MatrixX3d::Constant(10, 3, 0.1);
  const SmootherResult r = smooth_path(u, Eigen::VectorXd::Zero(10), {{5, 0.05, SwitchType::kWS, Activity::kWalking, Activity::kStanding}}, map);
  EXPECT_EQ(r.updates.size(), 0u);
  EXPECT_EQ(r.skipped, 1u);
  EXPECT_THROW(smooth_path(u, Eigen::VectorXd::Zero(9), {}, map), std::invalid_argument);
}

TEST(PathError, ParallelOffsetAndResampling) {
  Eigen::MatrixX3d truth_p(2, 3), est(2, 3);
  truth_p << 0, 0, 0, 10, 0, 0;
  est << 0, 0.3, 0, 10, 0.3, 0;
  const Eigen::MatrixX3d r = resample_by_length(truth_p, 0.05);
  EXPECT_EQ(r.rows(), 201);
  Truth t{Eigen::Vector2d(0, 10), truth_p, {}};
  const PathErrors e = path_errors(t, Eigen::Vector2d(0, 10), est);
  EXPECT_NEAR(e.error_m, 0.3, 1e-12);
  EXPECT_NEAR(e.error_cm_per_m, 3.0, 1e-10);
  EXPECT_NEAR(e.rms_m, 0.3, 1e-12);
  EXPECT_NEAR(e.final_m, 0.3, 1e-12);
  EXPECT_NEAR(e.path_length_m, 10.0, 1e-12);
}

TEST(SwitchMap, ParsesAndRejectsBadMaps) {
  const SwitchMap m = parse_switch_map(
      R"({"dimension": 2, "switches": [{"type": "WS", "mean": [16.5, 0]},
          {"type": "WT", "mean": [66, 0], "variance": 0.09, "label": "end"},
          {"type": "WT", "mean": [33, 0], "covariance": [[0.04, 0.01], [0.01, 0.04]]}]})",
      "m.json");
  ASSERT_EQ(m.locations.size(), 3u);
  EXPECT_DOUBLE_EQ(m.locations[0].covariance(0, 0), 0.01);  // Table 5.3 default for WS
  EXPECT_DOUBLE_EQ(m.locations[1].covariance(1, 1), 0.09);
  EXPECT_EQ(m.locations[1].label, "end");
  EXPECT_EQ(m.nearest(SwitchType::kWT, Eigen::Vector3d(40, 3, 0)), 2u);
  EXPECT_FALSE(m.nearest(SwitchType::kWZ, Eigen::Vector3d::Zero()));
  auto expect_error = [](const std::string& json, const std::string& needle) {
    try {
      parse_switch_map(json, "bad.json");
      ADD_FAILURE() << "no error for " << json;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    }
  };
  expect_error(R"({"switches": [{"type": "XY", "mean": [0, 0]}]})", "unknown switch type");
  expect_error(R"({"switches": [{"type": "WS", "mean": [0, 0], "covariance": [[1, 2], [2, 1]]}]})", "positive definite");
  expect_error(R"({"switches": [{"type": "WS", "mean": [0, 0], "covariance": [[1, 0.5], [0, 1]]}]})", "positive definite");
  expect_error(R"({"dimension": 3, "switches": [{"type": "WS", "mean": [0, 0]}]})", "mean");
  expect_error(R"({"switches": [{"type": "WS", "mean": [0, 0], "variance": -1}]})", "variance");
  expect_error(R"({"dimension": 4, "switches": []})", "dimension");
  expect_error(R"({"switches": 3})", "switches");
  expect_error(R"([1, 2)", "JSON");
}

// ---- the whole pipeline on the simulator -------------------------------------------
TEST(Localize, StraightWalkWithPerfectSensorsIsWithinOneCmPerMetre) {
  SimulateOptions so;
  so.errors.enabled = false;
  const Simulation sim = simulate_walk(scenario_preset("exp1"), subject_preset("S3"), so);
  LocalizeOptions lo;
  lo.updates = false;
  const Localization l = localize(sim.recording, sim.map, lo);
  const PathErrors e = path_errors(sim.truth, l.time, l.zupt);
  EXPECT_NEAR(e.path_length_m, 66.0, 0.5);
  EXPECT_LT(e.error_cm_per_m, 1.0);
  EXPECT_EQ(l.smoother.updates.size(), 0u);
}

TEST(Localize, UpdatesCutTheErrorAndEndOnTheFinalStop) {
  const Simulation sim = simulate_walk(scenario_preset("exp3"), subject_preset("S2"));
  const Localization l = localize(sim.recording, sim.map);
  const PathErrors zupt = path_errors(sim.truth, l.time, l.zupt), with = path_errors(sim.truth, l.time, l.smoothed);
  EXPECT_GT(l.smoother.updates.size(), 3u);
  EXPECT_LT(with.error_cm_per_m, 0.5 * zupt.error_cm_per_m);
  EXPECT_LT(with.final_m, 0.05);  // the walk ends standing on a WS point
}

TEST(Localize, RecordingWithoutQuaternionsGoesThroughTheAhrsFilter) {
  Simulation sim = simulate_walk(scenario_preset("exp1"), subject_preset("S3"));
  const Localization with_q = localize(sim.recording, sim.map);
  for (UnitRecording& u : sim.recording.units) u.orientation.clear();
  const Localization no_q = localize(sim.recording, sim.map);
  EXPECT_EQ(no_q.orientation_estimated.size(), sim.recording.units.size());
  const PathErrors a = path_errors(sim.truth, with_q.time, with_q.smoothed), b = path_errors(sim.truth, no_q.time, no_q.smoothed);
  EXPECT_LT(b.error_cm_per_m, 1.0) << "device " << a.error_cm_per_m;
  EXPECT_EQ(no_q.activities.switches.size(), with_q.activities.switches.size());
}

TEST(Localize, MalformedRecordingsGiveClearErrors) {
  const Simulation sim = simulate_walk(scenario_preset("exp1"), subject_preset("S1"));
  auto expect_error = [&](Recording r, const std::string& needle) {
    try {
      localize(r, sim.map);
      ADD_FAILURE() << "no error, expected " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  Recording no_feet = sim.recording;
  std::erase_if(no_feet.units, [](const UnitRecording& u) { return u.unit == BodyUnit::kLeftFoot || u.unit == BodyUnit::kRightFoot; });
  expect_error(no_feet, "left_foot");
  Recording unsorted = sim.recording;
  std::swap(unsorted.units[0].time[10], unsorted.units[0].time[11]);
  expect_error(unsorted, "not strictly increasing");
  Recording nan = sim.recording;
  nan.units[1].accel(50, 2) = std::numeric_limits<double>::quiet_NaN();
  expect_error(nan, "non-finite");
  Recording bad_q = sim.recording;
  bad_q.units[2].orientation[7].coeffs() *= 1.1;
  expect_error(bad_q, "norm");
  Recording twice = sim.recording;
  twice.units.push_back(twice.units[0]);
  expect_error(twice, "two");
}

}  // namespace
}  // namespace isense::pdr
