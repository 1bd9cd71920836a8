// `isense pdr ...`: pedestrian localization with simultaneous activity recognition (Ch. 5).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "isense/core/atomic_file.hpp"
#include "isense/core/error.hpp"
#include "isense/har/dataset.hpp"
#include "isense/pdr/localize.hpp"
#include "isense/pdr/path_error.hpp"
#include "isense/pdr/recording_io.hpp"
#include "isense/pdr/reproduction.hpp"
#include "isense/pdr/simulator.hpp"
#include "isense/pdr/truth_io.hpp"

namespace isense::cli {
namespace {

namespace fs = std::filesystem;
using namespace isense::pdr;

struct LocalizeArgs {
  std::string in, map, truth, out, columns, accel_unit = "m/s2", rate_unit = "rad/s", angle_unit, frame, detector = "angular-rate",
                                            heading = "chest", foot, ahrs = "madgwick", stairs = "auto";
  double time_scale = 1.0;
  bool no_updates = false;
};

UnitReadOptions read_options(const LocalizeArgs& a) {
  UnitReadOptions o;
  if (!a.columns.empty()) o.columns = parse_column_map(a.columns);
  o.accel = a.accel_unit == "g" ? AccelUnit::kG : AccelUnit::kMetersPerSecond2;
  o.rate = a.rate_unit == "deg/s" ? RateUnit::kDegPerS : RateUnit::kRadPerS;
  if (!a.angle_unit.empty()) o.angle = a.angle_unit == "deg" ? AngleUnit::kDeg : AngleUnit::kRad;
  if (!a.frame.empty()) o.frame = a.frame == "ned" ? Frame::kNedZDown : Frame::kEnuZUp;
  o.time_scale = a.time_scale;
  o.warning = [](const std::string& w) { std::cerr << "warning: " << w << "\n"; };
  return o;
}

bool has_type(const SwitchMap& m, SwitchType t) {
  for (const auto& l : m.locations)
    if (l.type == t) return true;
  return false;
}

/// --stairs dsa: Sec. 5.4.1's k-NN on the Daily and Sports Activities legs (the full data
/// if present, else the embedded subset).
std::unique_ptr<StairsClassifier> stairs_model(const std::string& mode, const Recording& rec) {
  if (mode != "dsa") return nullptr;
  if (!rec.find(BodyUnit::kRightKnee) || !rec.find(BodyUnit::kLeftKnee)) {
    throw UsageError("--stairs dsa needs right_knee and left_knee units");
  }
  fs::path data = har::full_data_path();
  if (data.empty()) data = har::embedded_data_path();
  har::LoadOptions lo;
  lo.activities = {4, 5, 8, 9};
  auto model = std::make_unique<StairsClassifier>();
  model->train_dsa(har::load_dataset(data, lo));
  return model;
}

void write_path_csv(const fs::path& path, const Localization& l) {
  std::string s = "time,x,y,z,x_causal,y_causal,z_causal,x_zupt,y_zupt,z_zupt,heading,activity\n";
  for (Eigen::Index k = 0; k < l.time.size(); ++k)
    s += fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{}\n", l.time[k], l.smoothed(k, 0),
                     l.smoothed(k, 1), l.smoothed(k, 2), l.causal(k, 0), l.causal(k, 1), l.causal(k, 2), l.zupt(k, 0), l.zupt(k, 1),
                     l.zupt(k, 2), l.dead_reckoning.heading[k], to_string(l.activities.activity[static_cast<std::size_t>(k)]));
  core::write_file_atomic(path, s);
}

void run_localize(const LocalizeArgs& a, const Context& ctx) {
  const fs::path dir = a.in;
  Recording rec = read_recording_dir(dir, read_options(a));
  const fs::path map_path = a.map.empty() ? dir / "map.json" : fs::path(a.map);
  const SwitchMap map = read_switch_map(map_path);
  LocalizeOptions o;
  o.dead_reckoning.stance.detector = stance_detector_from_string(a.detector);
  o.dead_reckoning.heading = a.heading == "foot" ? HeadingSource::kFoot : HeadingSource::kChest;
  if (!a.foot.empty()) o.dead_reckoning.distance_foot = a.foot == "left" ? BodyUnit::kLeftFoot : BodyUnit::kRightFoot;
  o.ahrs.method = *ahrs_method_from_string(a.ahrs);
  o.updates = !a.no_updates;
  o.stairs_from_height =
      a.stairs == "height" || (a.stairs == "auto" && (has_type(map, SwitchType::kWZ) || has_type(map, SwitchType::kST)));
  const auto stairs = o.stairs_from_height ? nullptr : stairs_model(a.stairs, rec);
  o.stairs = stairs.get();
  const Localization l = localize(rec, map, o);
  write_path_csv(a.out, l);

  nlohmann::json j = {{"dimension", l.dimension}, {"samples", l.time.size()}, {"switches", l.activities.switches.size()},
                      {"updates", l.smoother.updates.size()}, {"skipped_switches", l.smoother.skipped}};
  std::vector<std::string> estimated;
  for (const BodyUnit u : l.orientation_estimated) estimated.push_back(to_string(u));
  j["orientation_estimated"] = estimated;
  j["distance_unit"] = to_string(l.dead_reckoning.distance_unit);
  j["heading_unit"] = to_string(l.dead_reckoning.heading_unit);
  const fs::path truth_path = a.truth.empty() ? dir / "truth.csv" : fs::path(a.truth);
  if (!a.truth.empty() || fs::exists(truth_path)) {
    const Truth truth = read_truth_csv(truth_path);
    PathErrorOptions eo;
    eo.dimension = l.dimension;
    const PathErrors zupt = path_errors(truth, l.time, l.zupt, eo), with = path_errors(truth, l.time, l.smoothed, eo);
    j["path_length_m"] = zupt.path_length_m;
    j["error_cm_per_m_without_updates"] = zupt.error_cm_per_m;
    j["error_cm_per_m_with_updates"] = with.error_cm_per_m;
    j["update_error_cm_per_m"] = update_error_cm_per_m(truth, l.time, l.smoother.updates, l.dimension);
    j["rms_m_without_updates"] = zupt.rms_m;
    j["rms_m_with_updates"] = with.rms_m;
    j["final_m_without_updates"] = zupt.final_m;
    j["final_m_with_updates"] = with.final_m;
  } else {
    j["path_length_m"] = nullptr;
    j["error_cm_per_m_without_updates"] = nullptr;
    j["error_cm_per_m_with_updates"] = nullptr;
  }
  if (ctx.json) {
    print_json(j);
    return;
  }
  std::cout << fmt::format("{} samples, {} switches, {} position updates; path written to {}\n", l.time.size(),
                           l.activities.switches.size(), l.smoother.updates.size(), a.out);
  if (!j["path_length_m"].is_null())
    std::cout << fmt::format("path {:.1f} m: error {:.2f} cm/m with ZUPT only, {:.2f} cm/m with updates\n", j["path_length_m"].get<double>(),
                             j["error_cm_per_m_without_updates"].get<double>(), j["error_cm_per_m_with_updates"].get<double>());
}

struct SimulateArgs {
  std::string scenario, subject = "S1", out;
  double rate = 100.0;
  bool perfect = false;
};

void run_simulate(const SimulateArgs& a, const Context& ctx) {
  SimulateOptions o;
  o.rate_hz = a.rate;
  o.seed = ctx.seed;
  if (a.perfect) o.errors.enabled = false;
  const Simulation sim = simulate_walk(scenario_preset(a.scenario), subject_preset(a.subject), o);
  write_simulation(a.out, sim);
  const nlohmann::json j = {{"scenario", a.scenario}, {"subject", a.subject}, {"seed", ctx.seed}, {"out", a.out},
                            {"duration_s", sim.truth.time[sim.truth.time.size() - 1] - sim.truth.time[0]},
                            {"path_length_m", sim.truth.path_length()}, {"switch_locations", sim.map.locations.size()}};
  if (ctx.json) {
    print_json(j);
    return;
  }
  std::cout << fmt::format("{} / {}: {:.1f} s, {:.1f} m walked; units, map.json and truth.csv in {}\n", a.scenario, a.subject,
                           j["duration_s"].get<double>(), j["path_length_m"].get<double>(), a.out);
}

struct ReproduceArgs {
  std::string out = "docs/results/pdr.md";
  std::string subjects;
};

void run_reproduce(const ReproduceArgs& a, const Context& ctx) {
  PdrReproductionOptions o;
  o.seed = ctx.seed;
  o.threads = ctx.threads;
  const fs::path out = a.out;
  o.figures_dir = out.parent_path() / out.stem();
  o.figure_link = out.stem().string();
  const std::string report = reproduce_pdr(o);
  core::write_file_atomic(out, report);
  if (ctx.json) print_json({{"out", a.out}});
  else std::cout << "wrote " << a.out << "\n";
}

}  // namespace

void register_pdr(CLI::App& root, Context& ctx) {
  auto* pdr = root.add_subcommand("pdr", "Pedestrian dead reckoning with activity-switch updates (Ch. 5)");
  pdr->require_subcommand(1);

  auto sa = std::make_shared<SimulateArgs>();
  auto* sim = pdr->add_subcommand("simulate", "Five body-worn units walking a thesis scenario: one CSV per unit, map.json, truth.csv (uses --seed)");
  sim->add_option("--scenario", sa->scenario, "exp1 … exp11, building3d, spiral-stairs")->required();
  sim->add_option("--subject", sa->subject, "S1 … S8 (Table 5.2)")->capture_default_str();
  sim->add_option("--rate", sa->rate, "Sample rate, Hz")->check(CLI::PositiveNumber)->capture_default_str();
  sim->add_flag("--perfect", sa->perfect, "No sensor errors (perfect units)");
  sim->add_option("--out", sa->out, "Output directory")->required();
  on_run(sim, ctx, [sa, &ctx] { run_simulate(*sa, ctx); });

  auto la = std::make_shared<LocalizeArgs>();
  auto* loc = pdr->add_subcommand("localize", "ZUPT dead reckoning, activity switches and the forward-backward smoother on a map");
  loc->add_option("--in", la->in, "Directory with left_foot/right_foot/left_knee/right_knee/chest .csv or Xsens .txt files")
      ->required()->check(CLI::ExistingDirectory);
  loc->add_option("--map", la->map, "Switch map JSON (default: DIR/map.json)");
  loc->add_option("--truth", la->truth, "Ground truth CSV time,x,y,z (default: DIR/truth.csv if present)");
  loc->add_flag("--no-updates", la->no_updates, "ZUPT dead reckoning only");
  loc->add_option("--out", la->out, "Path CSV: smoothed, causal and ZUPT-only positions, heading, activity")->required();
  loc->add_option("--columns", la->columns, "Column mapping for foreign CSV, e.g. time=Timestamp,ax=AccX,... (docs/pdr_io.md)");
  loc->add_option("--accel-unit", la->accel_unit, "m/s2 or g")->check(CLI::IsMember({"m/s2", "g"}))->capture_default_str();
  loc->add_option("--rate-unit", la->rate_unit, "rad/s or deg/s")->check(CLI::IsMember({"rad/s", "deg/s"}))->capture_default_str();
  loc->add_option("--angle-unit", la->angle_unit, "rad or deg (roll/pitch/yaw columns)")->check(CLI::IsMember({"rad", "deg"}));
  loc->add_option("--frame", la->frame, "enu (z up) or ned (z down)")->check(CLI::IsMember({"enu", "ned"}));
  loc->add_option("--time-scale", la->time_scale, "Seconds per time-column unit (0.001 for ms)")->check(CLI::PositiveNumber);
  loc->add_option("--detector", la->detector, "Stance detector: angular-rate (Eq. 5.2), accel-variance, accel-magnitude, shoe")
      ->check(CLI::IsMember({"angular-rate", "accel-variance", "accel-magnitude", "shoe"}))->capture_default_str();
  loc->add_option("--heading", la->heading, "chest (thesis) or foot")->check(CLI::IsMember({"chest", "foot"}))->capture_default_str();
  loc->add_option("--foot", la->foot, "Foot for the distance: right (default) or left")->check(CLI::IsMember({"left", "right"}));
  loc->add_option("--ahrs", la->ahrs, "Orientation filter for units without quaternions: madgwick, mahony, gyro")
      ->check(CLI::IsMember({"madgwick", "mahony", "gyro"}))->capture_default_str();
  loc->add_option("--stairs", la->stairs,
                  "Stairs recognition: auto (foot height when the map has WZ or ST switches), height, dsa (Sec. 5.4.1's k-NN on the "
                  "Daily and Sports Activities legs; needs both knee units), none")
      ->check(CLI::IsMember({"auto", "height", "dsa", "none"}))->capture_default_str();
  on_run(loc, ctx, [la, &ctx] { run_localize(*la, ctx); });

  auto ra = std::make_shared<ReproduceArgs>();
  auto* rep = pdr->add_subcommand("reproduce", "Tables 5.4-5.9, the 3-D building and the spiral stairs on the simulator");
  rep->add_option("--out", ra->out, "Markdown report; figures go to a folder named after it")->capture_default_str();
  on_run(rep, ctx, [ra, &ctx] { run_reproduce(*ra, ctx); });
}

}  // namespace isense::cli
