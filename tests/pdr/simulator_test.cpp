// Known answers for the walk simulator: Table 5.1's path lengths, the gait's stance
// fraction, exact consistency of f, ω and q with the truth motion, the maps, file output,
// switchable errors, and the thesis-level ZUPT error with the default errors.
#include "isense/pdr/simulator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>

#include "isense/core/error.hpp"
#include "isense/pdr/dead_reckoning.hpp"
#include "isense/pdr/path_error.hpp"
#include "isense/pdr/recording_io.hpp"
#include "isense/pdr/scenario.hpp"
#include "isense/pdr/switch_map.hpp"
#include "isense/pdr/truth_io.hpp"

namespace isense::pdr {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;

SimulateOptions perfect(double rate = 100) {
  SimulateOptions o;
  o.rate_hz = rate;
  o.errors.enabled = false;
  return o;
}

const Simulation& exp1_perfect() {
  static const Simulation sim = simulate_walk(scenario_preset("exp1"), subject_preset("S3"), perfect());
  return sim;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PdrSimulator, PathLengthsMatchTable51) {
  const double table[11] = {66, 66, 132, 132, 222, 222, 90, 90, 33.9, 96.2, 96.2};
  for (int i = 0; i < 11; ++i) {
    const Scenario sc = scenario_preset("exp" + std::to_string(i + 1));
    EXPECT_DOUBLE_EQ(sc.nominal_length_m, table[i]);
    const Simulation sim = simulate_walk(sc, subject_preset("S1"), perfect(20));
    EXPECT_NEAR(sim.truth.path_length(), table[i], 0.02 * table[i]) << sc.name;
  }
  for (const char* name : {"building3d", "spiral-stairs"}) {
    const Scenario sc = scenario_preset(name);
    const Simulation sim = simulate_walk(sc, subject_preset("S8"), perfect(20));
    EXPECT_NEAR(sim.truth.path_length(), planned_length(sc), 0.02 * planned_length(sc)) << name;
  }
  EXPECT_NEAR(planned_length(scenario_preset("spiral-stairs")), 8 * std::hypot(2 * kPi * 0.8, 18 * 0.17), 1e-9);
}

TEST(PdrSimulator, ScenarioMapsValidateAndEndOnAStandingPoint) {
  for (const auto& name : scenario_names()) {
    const Scenario sc = scenario_preset(name);
    EXPECT_NO_THROW(sc.Validate()) << name;
    const bool hall = name.size() > 3 && name.rfind("exp", 0) == 0 && std::stoi(name.substr(3)) >= 5;
    EXPECT_EQ(!sc.whole_map.locations.empty(), hall) << name;
    const Simulation sim = simulate_walk(sc, subject_preset("S5"), perfect(20));
    const Eigen::Vector3d end = sim.truth.position.bottomRows(1).transpose();
    const auto ws = sc.map.nearest(SwitchType::kWS, end);
    ASSERT_TRUE(ws) << name;
    EXPECT_LT((sc.map.locations[*ws].mean - end).norm(), 1e-6) << name;
    EXPECT_EQ(sim.truth.activity.back(), Activity::kStanding) << name;
    EXPECT_LT(sim.truth.position.row(0).norm() - sc.start.norm(), 1e-12);
  }
  auto count = [](const SwitchMap& m, SwitchType t) {
    return std::count_if(m.locations.begin(), m.locations.end(), [&](const SwitchLocation& l) { return l.type == t; });
  };
  const Scenario out = scenario_preset("exp3");
  EXPECT_EQ(count(out.map, SwitchType::kWS), 4);
  EXPECT_EQ(count(out.map, SwitchType::kWT), 2);
  EXPECT_TRUE(out.map.nearest(SwitchType::kWT, Eigen::Vector3d(66, 0, 0)));
  const Scenario b = scenario_preset("building3d");
  EXPECT_EQ(b.map.dimension, 3);
  EXPECT_EQ(count(b.map, SwitchType::kWS), 1);
  EXPECT_EQ(count(b.map, SwitchType::kWT), 10);
  EXPECT_EQ(count(b.map, SwitchType::kWZ), 6);
  const Scenario sp = scenario_preset("spiral-stairs");
  EXPECT_EQ(count(sp.map, SwitchType::kST), 80);
  EXPECT_EQ(count(sp.map, SwitchType::kWS), 2);
  for (const auto& l : sp.map.locations) {  // every ST point on the helix
    if (l.type == SwitchType::kST) {
      EXPECT_NEAR(std::hypot(l.mean.x(), l.mean.y() - 0.8), 0.8, 1e-9);
    }
  }
  // Sports hall: the 36 extra WT points of experiment 9's fix, 10° apart on the circle.
  const SwitchMap plain = sports_hall_map(false), fixed = sports_hall_map(true);
  EXPECT_EQ(fixed.locations.size(), plain.locations.size() + 36);
  EXPECT_EQ(count(plain, SwitchType::kWT), 16);
  EXPECT_EQ(count(plain, SwitchType::kWS), 10);
  const Eigen::Vector2d c(kHallCircleCenterX, kHallCircleCenterY);
  for (std::size_t i = plain.locations.size(); i < fixed.locations.size(); ++i) {
    const Eigen::Vector2d p = fixed.locations[i].mean.head<2>() - c;
    EXPECT_NEAR(p.norm(), kHallCircleRadius, 1e-12);
    if (i > plain.locations.size()) {
      const Eigen::Vector2d q = fixed.locations[i - 1].mean.head<2>() - c;
      EXPECT_NEAR(std::acos(p.dot(q) / (p.norm() * q.norm())), kPi / 18, 1e-9);
    }
  }
  EXPECT_NO_THROW(fixed.Validate());
  EXPECT_EQ(scenario_preset("exp9").whole_map.locations.size(), plain.locations.size());
}

TEST(PdrSimulator, StanceIsAboutSixtyPercentOfTheGaitCycle) {
  for (const char* name : {"S1", "S4", "S7"}) {
    const Subject s = subject_preset(name);
    const Simulation sim = simulate_walk(scenario_preset("exp1"), s, perfect());
    for (const auto* stance : {&sim.left_stance, &sim.right_stance}) {
      std::size_t walking = 0, still = 0;
      for (std::size_t i = 0; i < stance->size(); ++i)
        if (sim.truth.activity[i] == Activity::kWalking) ++walking, still += (*stance)[i];
      const double fraction = static_cast<double>(still) / static_cast<double>(walking);
      EXPECT_GT(fraction, 0.5) << name;
      EXPECT_LT(fraction, 0.7) << name;
      EXPECT_NEAR(fraction, s.stance_fraction, 0.03) << name;
    }
  }
}

TEST(PdrSimulator, PerfectUnitsAtRestReadGravityAndStanceIsQuiet) {
  const Simulation& sim = exp1_perfect();
  for (int f = 0; f < 2; ++f) {
    const UnitRecording& foot = sim.recording.at(f == 0 ? BodyUnit::kLeftFoot : BodyUnit::kRightFoot);
    const auto& rest = f == 0 ? sim.left_stance : sim.right_stance;
    double peak = 0;
    std::size_t run_start = 0, quiet = 0, stances = 0;
    for (std::size_t i = 0; i < foot.size(); ++i) {
      const double w = foot.gyro.row(static_cast<Eigen::Index>(i)).norm();
      peak = std::max(peak, w);
      if (rest[i]) {
        EXPECT_NEAR(foot.accel.row(static_cast<Eigen::Index>(i)).norm(), kG, 1e-9) << i;
        if (i == 0 || !rest[i - 1]) run_start = i, quiet = 0;
        if (w < 1.0) ++quiet;
      }
      if (rest[i] && (i + 1 == foot.size() || !rest[i + 1]) && run_start > 0 && i + 1 < foot.size()) {
        ++stances;  // a stance between two swings: ≥ 0.25 s below Ω_T = 1 rad/s
        EXPECT_GE(static_cast<double>(quiet) / 100.0, 0.25) << "stance ending at sample " << i;
      }
    }
    EXPECT_GT(stances, 35u);  // 66 m in 0.75-m steps: ~44 strides per foot
    EXPECT_GT(peak, 4.0);  // foot pitch rates of 4–7 rad/s in swing
    EXPECT_LT(peak, 8.0);
  }
  for (const UnitRecording& u : sim.recording.units)
    for (std::size_t i = 0; i < u.size(); ++i)
      if (sim.truth.activity[i] == Activity::kStanding) {
        EXPECT_NEAR(u.accel.row(static_cast<Eigen::Index>(i)).norm(), kG, 1e-9);
        EXPECT_LT(u.gyro.row(static_cast<Eigen::Index>(i)).norm(), 1e-9);
      }
}

TEST(PdrSimulator, AlignmentResetGivesIdentityAtStart) {
  SimulateOptions o;
  const Simulation sim = simulate_walk(scenario_preset("exp7"), subject_preset("S2"), o);
  for (const UnitRecording& u : sim.recording.units) {
    EXPECT_NEAR(u.orientation.front().angularDistance(Eigen::Quaterniond::Identity()), 0, 1e-12);
    EXPECT_EQ(u.mag.rows(), static_cast<Eigen::Index>(u.size()));
  }
  EXPECT_DOUBLE_EQ(sim.truth.time[1] - sim.truth.time[0], 0.01);
}

// ω and q are one motion: the quaternion kinematics q̇ = ½ q ⊗ (0, ω) reproduce q.
// RK4 on 100-Hz samples, ω between samples by cubic Hermite interpolation.
TEST(PdrSimulator, IntegratedAngularRateReproducesTheQuaternion) {
  const Simulation& sim = exp1_perfect();
  auto qdot = [](const Eigen::Quaterniond& q, const Eigen::Vector3d& w) {
    const Eigen::Quaterniond p = q * Eigen::Quaterniond(0, w.x(), w.y(), w.z());
    return Eigen::Vector4d(0.5 * p.coeffs());
  };
  for (BodyUnit unit : {BodyUnit::kRightFoot, BodyUnit::kLeftFoot, BodyUnit::kLeftKnee, BodyUnit::kChest}) {
    const UnitRecording& u = sim.recording.at(unit);
    const Eigen::Index a = 500, b = 1500;  // 10 s of walking after the 5-s stand
    const double dt = u.time[1] - u.time[0];
    auto w = [&](Eigen::Index k) { return Eigen::Vector3d(u.gyro.row(k).transpose()); };
    Eigen::Quaterniond q = u.orientation[a];
    double worst = 0;
    for (Eigen::Index k = a; k < b; ++k) {
      const Eigen::Vector3d w0 = w(k), w1 = w(k + 1);
      const Eigen::Vector3d m0 = 0.5 * (w(k + 1) - w(k - 1)), m1 = 0.5 * (w(k + 2) - w(k));
      const Eigen::Vector3d wm = 0.5 * (w0 + w1) + 0.125 * (m0 - m1);  // Hermite at the midpoint
      auto add = [](const Eigen::Quaterniond& q0, const Eigen::Vector4d& d, double h) {
        Eigen::Quaterniond r;
        r.coeffs() = q0.coeffs() + h * d;
        return r;
      };
      const Eigen::Vector4d k1 = qdot(q, w0), k2 = qdot(add(q, k1, dt / 2), wm), k3 = qdot(add(q, k2, dt / 2), wm),
                            k4 = qdot(add(q, k3, dt), w1);
      q.coeffs() += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      q.normalize();
      worst = std::max(worst, q.angularDistance(u.orientation[static_cast<std::size_t>(k + 1)]));
    }
    EXPECT_LT(worst, 1e-3) << to_string(unit);
  }
}

// f is the same motion: (R f − g) integrated twice over one stride gives the stride.
TEST(PdrSimulator, IntegratedSpecificForceReproducesTheStride) {
  const Simulation& sim = exp1_perfect();
  const UnitRecording& foot = sim.recording.at(BodyUnit::kRightFoot);
  const Eigen::MatrixX3d& pos = sim.unit_position[1];
  const auto& rest = sim.right_stance;
  int strides = 0;
  for (std::size_t i = 600; i + 1 < foot.size() && strides < 5; ++i) {
    if (!(rest[i] && !rest[i + 1])) continue;  // last stance sample before a swing
    std::size_t j = i + 1;
    while (j < foot.size() && !rest[j]) ++j;
    Eigen::Vector3d v = Eigen::Vector3d::Zero(), p = Eigen::Vector3d::Zero();
    auto acc = [&](std::size_t k) {
      return Eigen::Vector3d(foot.orientation[k] * Eigen::Vector3d(foot.accel.row(static_cast<Eigen::Index>(k)).transpose()) -
                             Eigen::Vector3d(0, 0, kG));
    };
    for (std::size_t k = i; k < j; ++k) {
      const double dt = foot.time[static_cast<Eigen::Index>(k + 1)] - foot.time[static_cast<Eigen::Index>(k)];
      // Exact for an acceleration linear between samples.
      p += dt * v + dt * dt * (acc(k) / 3 + acc(k + 1) / 6);
      v += 0.5 * dt * (acc(k) + acc(k + 1));
    }
    const Eigen::Vector3d truth = (pos.row(static_cast<Eigen::Index>(j)) - pos.row(static_cast<Eigen::Index>(i))).transpose();
    EXPECT_GT(truth.norm(), 1.0);
    EXPECT_LT((p - truth).norm(), 0.01) << "stride from sample " << i;
    EXPECT_LT(v.norm(), 0.05);  // trapezoid error at 100 Hz; the position is what matters
    ++strides;
    i = j;
  }
  EXPECT_EQ(strides, 5);
}

TEST(PdrSimulator, MagnetometerNormIsConstantWithoutDisturbances) {
  const Simulation& sim = exp1_perfect();
  for (const UnitRecording& u : sim.recording.units)
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(u.size()); ++i) ASSERT_NEAR(u.mag.row(i).norm(), 45.0, 1e-9);
  // The dip: the field makes 60° with the horizontal at the start.
  const Eigen::Vector3d m0 = sim.recording.at(BodyUnit::kChest).mag.row(0).transpose();
  EXPECT_NEAR(std::atan2(-m0.z(), m0.head<2>().norm()), kPi / 3, 1e-12);
  // Only the disturbance switched on: the lamp post at x = 41 changes |m| there.
  SimulateOptions o;
  o.errors.sensor_noise = o.errors.sensor_bias = o.errors.chest_dislocation = o.errors.foot_misalignment = 0;
  o.errors.orientation_filter = o.errors.threshold_style = 0;
  o.errors.quantization = false;
  const Simulation d = simulate_walk(scenario_preset("exp1"), subject_preset("S3"), o);
  double lo = 1e9, hi = 0;
  for (Eigen::Index i = 0; i < d.truth.time.size(); ++i) {
    const double n = d.recording.at(BodyUnit::kChest).mag.row(i).norm();
    lo = std::min(lo, n), hi = std::max(hi, n);
  }
  EXPECT_GT(hi - lo, 1.0);
}

TEST(PdrSimulator, ChestHeadingRipplesWithTheSteps) {
  const Simulation& sim = exp1_perfect();
  const UnitRecording& chest = sim.recording.at(BodyUnit::kChest);
  const double sway = sim.subject.chest_sway_rad;
  double left = 0, right = 0;
  for (std::size_t i = 700; i < 1500; ++i) {
    const Eigen::Matrix3d r = chest.orientation[i].toRotationMatrix();
    const double ripple = std::atan2(r(1, 0), r(0, 0)) - sim.heading[static_cast<Eigen::Index>(i)];
    EXPECT_LT(std::abs(ripple), sway + 1e-9);
    // Right foot swinging, left foot down: the chest turns left (Fig. 5.7), and vice versa.
    if (!sim.right_stance[i] && sim.left_stance[i]) right = std::max(right, ripple);
    if (!sim.left_stance[i] && sim.right_stance[i]) left = std::min(left, ripple);
  }
  EXPECT_GT(right, 0.9 * sway);
  EXPECT_LT(left, -0.9 * sway);
}

TEST(PdrSimulator, StairsMoveTheKneesDifferently) {
  const Simulation sim = simulate_walk(scenario_preset("building3d"), subject_preset("S8"), perfect(50));
  EXPECT_NEAR(sim.truth.position.col(2).minCoeff(), -4.16, 1e-9);
  EXPECT_NEAR(sim.truth.position.bottomRows(1)(0, 2), 0.0, 1e-9);
  const UnitRecording& knee = sim.recording.at(BodyUnit::kRightKnee);
  // Thigh flexion (knee-unit pitch; standing ≈ 0): larger going up stairs than walking.
  double walk = 0, up = 0;
  for (std::size_t i = 0; i < knee.size(); ++i) {
    const Eigen::Matrix3d r = knee.orientation[i].toRotationMatrix();
    const double flex = -std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    const double vz = i > 0 ? sim.truth.position(static_cast<Eigen::Index>(i), 2) - sim.truth.position(static_cast<Eigen::Index>(i - 1), 2) : 0;
    if (sim.truth.activity[i] == Activity::kWalking) walk = std::max(walk, flex);
    if (sim.truth.activity[i] == Activity::kStairs && vz > 0) up = std::max(up, flex);
  }
  EXPECT_GT(up, walk + 0.15) << "walk " << walk << " up " << up;
  const Simulation sp = simulate_walk(scenario_preset("spiral-stairs"), subject_preset("S8"), perfect(50));
  EXPECT_NEAR(sp.truth.position.bottomRows(1)(0, 2), 8 * 18 * 0.17, 1e-9);
  EXPECT_GT(std::count(sp.truth.activity.begin(), sp.truth.activity.end(), Activity::kStairs),
            static_cast<std::ptrdiff_t>(sp.truth.activity.size() / 2));
}

TEST(PdrSimulator, ReproducibleAndSubjectsDiffer) {
  const Scenario sc = scenario_preset("exp2");
  const Simulation a = simulate_walk(sc, subject_preset("S4"), {});
  const Simulation b = simulate_walk(sc, subject_preset("S4"), {});
  ASSERT_EQ(a.recording.units.size(), 5u);
  for (std::size_t u = 0; u < 5; ++u) {
    EXPECT_EQ(a.recording.units[u].accel, b.recording.units[u].accel);
    EXPECT_EQ(a.recording.units[u].gyro, b.recording.units[u].gyro);
  }
  const Subject s1 = subject_preset("S1"), s7 = subject_preset("S7");
  EXPECT_LT(s1.step_length_m, s7.step_length_m);  // taller, longer steps (0.415 × height)
  EXPECT_NEAR(s7.step_length_m / s7.height_m, 0.415, 0.02);
  EXPECT_NE(s1.stance_fraction, s7.stance_fraction);
  EXPECT_EQ(subject_names().size(), 8u);
  EXPECT_EQ(subject_preset("s6").weight_kg, 95);
  SimulateOptions other;
  other.seed = 7;
  const Simulation c = simulate_walk(sc, subject_preset("S4"), other);
  EXPECT_NE(a.recording.units[4].orientation.back().coeffs(), c.recording.units[4].orientation.back().coeffs());
  // Any rate: the same walk at 50 Hz.
  const Simulation slow = simulate_walk(sc, subject_preset("S4"), perfect(50));
  EXPECT_NEAR(slow.duration_s, a.duration_s, 1e-12);
  EXPECT_NEAR(static_cast<double>(slow.truth.time.size()), 0.5 * static_cast<double>(a.truth.time.size()), 1.0);
}

TEST(PdrSimulator, ThresholdDefeatingStyleIsSwitchable) {
  auto count = [](double style) {
    SimulateOptions o;
    o.errors.sensor_noise = o.errors.sensor_bias = 0;
    o.errors.threshold_style = style;
    const Subject s2 = subject_preset("S2");
    EXPECT_GT(s2.stance_wobble_probability, 0);
    const Simulation sim = simulate_walk(scenario_preset("exp1"), s2, o);
    const UnitRecording& foot = sim.recording.at(BodyUnit::kLeftFoot);
    int above = 0;
    for (std::size_t i = 20; i + 20 < foot.size(); ++i) {  // well inside a stance
      bool deep = true;
      for (std::size_t k = i - 20; k <= i + 20; ++k) deep = deep && sim.left_stance[k];
      if (deep && foot.gyro.row(static_cast<Eigen::Index>(i)).norm() > 1.0) ++above;
    }
    return above;
  };
  EXPECT_EQ(count(0), 0);
  EXPECT_GT(count(1), 0);
}

// Table 5.4's ZUPT-only errors are 0.2–6 cm/m; with the default errors the simulated
// walks land in that range, with perfect sensors well below it.
TEST(PdrSimulator, ZuptOnlyErrorIsAtTheThesisLevel) {
  auto error = [](const Simulation& sim) {
    const DeadReckoning dr = dead_reckon(sim.recording, {});
    return path_errors(sim.truth, dr.time, dr.path.rowwise() + sim.truth.position.row(0)).error_cm_per_m;
  };
  EXPECT_LT(error(exp1_perfect()), 0.3);
  double sum = 0;
  for (const char* name : {"S1", "S2", "S3", "S4"}) sum += error(simulate_walk(scenario_preset("exp3"), subject_preset(name), {}));
  EXPECT_GT(sum / 4, 0.5);
  EXPECT_LT(sum / 4, 4.0);
}

TEST(PdrSimulator, WritesFilesThatParse) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "isense_pdr_simulator_test";
  std::filesystem::remove_all(dir);
  const Simulation sim = simulate_walk(scenario_preset("exp9"), subject_preset("S6"), perfect(20));
  write_simulation(dir, sim);
  for (BodyUnit u : kBodyUnits) {
    const std::filesystem::path p = dir / (std::string(to_string(u)) + ".csv");
    std::ifstream in(p);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "time,ax,ay,az,gx,gy,gz,mx,my,mz,qw,qx,qy,qz");
    const UnitRecording r = read_unit_csv(p, u);
    EXPECT_EQ(r.size(), sim.recording.at(u).size());
    EXPECT_TRUE(r.has_orientation() && r.has_mag());
    EXPECT_NEAR((r.accel - sim.recording.at(u).accel).cwiseAbs().maxCoeff(), 0, 1e-6);
  }
  std::ifstream truth_in(dir / "truth.csv");
  std::string header;
  std::getline(truth_in, header);
  EXPECT_EQ(header, "time,x,y,z,activity");
  const Truth t = read_truth_csv(dir / "truth.csv");
  EXPECT_EQ(t.time.size(), sim.truth.time.size());
  EXPECT_EQ(t.activity, sim.truth.activity);
  EXPECT_EQ(read_switch_map(dir / "map.json").locations.size(), sim.map.locations.size());
  EXPECT_EQ(read_switch_map(dir / "whole_map.json").locations.size(), sim.whole_map.locations.size());
  std::filesystem::remove_all(dir);
  const Simulation outdoor = simulate_walk(scenario_preset("exp1"), subject_preset("S6"), perfect(10));
  write_simulation(dir, outdoor);
  EXPECT_TRUE(std::filesystem::exists(dir / "map.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "whole_map.json"));
  std::filesystem::remove_all(dir);
}

TEST(PdrSimulator, BadInputsNameTheField) {
  EXPECT_EQ(error_of([] { scenario_preset("exp12"); }).rfind("scenario:", 0), 0u);
  EXPECT_EQ(error_of([] { subject_preset("S9"); }).rfind("subject:", 0), 0u);
  const Scenario sc = scenario_preset("exp1");
  const Subject s = subject_preset("S1");
  for (double rate : {0.0, -100.0, std::nan("")}) {
    SimulateOptions o;
    o.rate_hz = rate;
    EXPECT_EQ(error_of([&] { simulate_walk(sc, s, o); }).rfind("rate_hz:", 0), 0u) << rate;
  }
  SimulateOptions o;
  o.errors.sensor_noise = -1;
  EXPECT_EQ(error_of([&] { simulate_walk(sc, s, o); }).rfind("errors.sensor_noise:", 0), 0u);
  Subject bad = s;
  bad.cadence_hz = 0;
  EXPECT_EQ(error_of([&] { simulate_walk(sc, bad, {}); }).rfind("cadence_hz:", 0), 0u);
  Scenario empty = sc;
  empty.legs.clear();
  EXPECT_NE(error_of([&] { simulate_walk(empty, s, {}); }).find("no legs"), std::string::npos);
  Scenario reverse = sc;  // a 180° reversal needs an explicit turn leg
  reverse.legs = {walk_to(5, 0), walk_to(0, 0), stand_for(1)};
  EXPECT_NE(error_of([&] { simulate_walk(reverse, s, perfect(20)); }).find("add a turn leg"), std::string::npos);
  EXPECT_THROW(add_circle_wt_points(empty.map, Eigen::Vector2d::Zero(), 1.0, 0), core::OptionError);
}

}  // namespace
}  // namespace isense::pdr
