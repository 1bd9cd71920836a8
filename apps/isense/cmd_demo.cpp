// `isense demo`: every capability on embedded defaults; outputs and a summary in --out.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "har_json.hpp"
#include "isense/core/atomic_file.hpp"
#include "isense/core/csv.hpp"
#include "isense/core/data_dir.hpp"
#include "isense/core/distance_transform.hpp"
#include "isense/core/error_criterion.hpp"
#include "isense/core/grid.hpp"
#include "isense/core/raster.hpp"
#include "isense/har/dataset.hpp"
#include "isense/har/evaluation.hpp"
#include "isense/har/features.hpp"
#include "isense/har/model_file.hpp"
#include "isense/imu/characterization_files.hpp"
#include "isense/imu/characterize.hpp"
#include "isense/imu/simulator.hpp"
#include "isense/imu/units.hpp"
#include "isense/mapfit/snake.hpp"
#include "isense/pdr/localize.hpp"
#include "isense/pdr/path_error.hpp"
#include "isense/pdr/path_figure.hpp"
#include "isense/pdr/simulator.hpp"
#include "isense/report/confusion_matrix.hpp"
#include "isense/report/raster_image.hpp"
#include "isense/sonar/reproduction.hpp"
#include "isense/sonar/techniques.hpp"

namespace isense::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Ch. 2 geometry: E(measured, reference) and the distance map of the reference.
nlohmann::json demo_map(const fs::path& out, std::string& summary) {
  const auto t0 = Clock::now();
  const fs::path dir = core::embedded_data_dir() / "maps";
  const core::PointSet ref = core::read_points_csv(dir / "demo-reference.csv");
  const core::PointSet meas = core::read_points_csv(dir / "demo-measured.csv");
  const auto e = core::error_criterion(meas, ref);
  // 525 × 525 cells over the room, the thesis's map size (Sec. 2.3).
  core::GridGeometry g = core::grid_covering(ref, 3.0 / 525.0, 0.1);
  const auto raster = core::rasterize(ref, g);
  const auto edt = core::distance_transform(raster.occupied);
  report::RasterImage img;
  img.values.resize(static_cast<Eigen::Index>(g.rows), static_cast<Eigen::Index>(g.cols));
  for (std::size_t r = 0; r < g.rows; ++r)
    for (std::size_t c = 0; c < g.cols; ++c)
      img.values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = edt.distance(r, c) * g.resolution;
  img.origin_x = g.x0 - 0.5 * g.resolution;
  img.origin_y = g.y0 - 0.5 * g.resolution;
  img.resolution = g.resolution;
  img.color_map = report::ColorMap::kViridis;
  img.color_bar_label = "distance to the reference map (m)";
  img.title = fmt::format("Distance map of the reference; E(measured, reference) = {:.4f} m", e.error);
  img.x_label = "x (m)";
  img.y_label = "y (m)";
  img.width_px = 900;
  img.height_px = 800;
  img.point_sets.push_back({"measured", meas, report::Color{255, 80, 80}, report::Marker::kDot, 1.5});
  report::write_raster_image(out / "map-distance.png", img);
  summary += fmt::format("- map: E(measured, reference) = {:.4f} m (measured→reference {:.4f}, reference→measured "
                         "{:.4f}); distance transform of a {}×{} grid in {:.1f} ms → map-distance.png\n",
                         e.error, e.a_to_b, e.b_to_a, g.rows, g.cols, 1e3 * edt.seconds);
  return {{"error", e.error}, {"a_to_b", e.a_to_b}, {"b_to_a", e.b_to_a}, {"grid", {g.rows, g.cols}},
          {"edt_seconds", edt.seconds}, {"seconds", since(t0)}};
}

/// Ch. 4 on the embedded real subset: P-fold k-NN, and train/predict on a held-out subject.
nlohmann::json demo_har(const fs::path& out, const Context& ctx, std::string& summary) {
  const auto t0 = Clock::now();
  const har::Dataset data = har::load_dataset(har::embedded_data_path());
  const Eigen::MatrixXd raw = har::extract_features(data, ctx.threads);
  const Eigen::VectorXi y = Eigen::Map<const Eigen::VectorXi>(data.activity.data(), static_cast<Eigen::Index>(data.size()));
  har::EvaluationOptions opt;
  opt.cv.scheme = har::CvScheme::PFold;
  opt.cv.repeats = 1;
  opt.cv.seed = ctx.seed;
  opt.threads = ctx.threads;
  opt.progress = false;
  const auto r = har::evaluate(raw, y, data.subject, har::kNumActivities, "knn", opt);
  report::ConfusionMatrixPlot p;
  p.counts = r.confusion;
  for (int c = 0; c < har::kNumActivities; ++c) p.class_names.push_back("A" + std::to_string(c + 1));
  p.title = fmt::format("k-NN, P-fold on the embedded subset ({:.1f} %)", r.accuracy);
  p.cell_text = report::CellText::kCount;
  p.width_px = 1000;
  p.height_px = 900;
  report::write_confusion_matrix(out / "har-confusion.png", p);
  // Train on subjects 1-7, predict subject 8 (never seen).
  har::Dataset train, test;
  for (std::size_t i = 0; i < data.size(); ++i) {
    har::Dataset& d = data.subject[i] == har::kNumSubjects - 1 ? test : train;
    d.signals.push_back(data.signals[i]);
    d.activity.push_back(data.activity[i]);
    d.subject.push_back(data.subject[i]);
    d.segment.push_back(data.segment[i]);
    d.source.push_back(data.source[i]);
  }
  har::ClassifierOptions copt;
  copt.seed = ctx.seed;
  const auto model = har::train_model(train, "knn", {}, copt);
  har::save_model(out / "har-knn.model", model);
  const auto preds = har::predict_segments(har::load_model(out / "har-knn.model"), test.signals, test.source);
  int correct = 0;
  for (std::size_t i = 0; i < preds.size(); ++i) correct += preds[i].label == test.activity[i];
  const double held_out = 100.0 * correct / static_cast<double>(std::max<std::size_t>(1, preds.size()));
  summary += fmt::format("- har: {} real segments, 1,170 features; k-NN (k=7) P-fold {:.1f} % → har-confusion.png; "
                         "model trained on subjects 1-7 → har-knn.model, {:.1f} % on subject 8 ({} segments)\n",
                         data.size(), r.accuracy, held_out, preds.size());
  nlohmann::json j = to_json(r);
  j.erase("confusion");
  return {{"segments", data.size()}, {"pfold_knn", j}, {"held_out_subject_accuracy", held_out}, {"seconds", since(t0)}};
}

// The thesis room: a wall-following run, its raw UAM and the DM map (Sec. 2.3), E of the
// raw arcs, PM, DM and a snake fitted to DM (Sec. 2.2.2) against the laser map.
nlohmann::json demo_sonar(const fs::path& out, const Context& ctx, std::string& summary) {
  const sonar::SonarRun run = sonar::simulate_run("thesis-room", {}, {}, {}, ctx.seed);
  const sonar::ArcMap map = sonar::build_arc_map(run.echoes);
  sonar::ProcessOptions po;
  po.seed = ctx.seed;
  const auto pm = sonar::process_arc_map(map, sonar::Method::pm, po);
  const auto dm = sonar::process_arc_map(map, sonar::Method::dm, po);
  const double e_raw = core::error_criterion(sonar::arc_map_points(map), run.laser).error;
  const double e_pm = core::error_criterion(pm.world, run.laser).error;
  const double e_dm = core::error_criterion(dm.world, run.laser).error;
  const auto snake = mapfit::fit_snake(dm.world);  // Sec. 2.2.2 with Table 2.2's parameters
  const double e_snake = core::error_criterion(snake.points, run.laser).error;
  sonar::write_map_figure(out / "sonar-dm.png", fmt::format("DM points (E = {:.3f} m), their snake (E = {:.3f} m)", e_dm, e_snake),
                          dm.world, run.laser, snake.points, "DM", "snake on DM");
  summary += fmt::format("- sonar: thesis room, {} echoes on {} poses; E vs laser: raw UAM {:.3f} m, PM {:.3f} m ({} points), "
                         "DM {:.3f} m ({} points), snake fitted to DM {:.3f} m ({:.2f} px, {:.0f} ms) → sonar-dm.png\n",
                         run.echoes.size(), run.poses.size(), e_raw, e_pm, pm.world.rows(), e_dm, dm.world.rows(), e_snake,
                         e_snake / snake.grid.resolution, snake.seconds * 1e3);
  return {{"echoes", run.echoes.size()}, {"poses", run.poses.size()}, {"error_raw", e_raw}, {"error_pm", e_pm}, {"error_dm", e_dm},
          {"points_pm", pm.world.rows()}, {"points_dm", dm.world.rows()}, {"error_snake_dm", e_snake}};
}

// One simulated hour of the standard MTx unit, characterized as Ch. 3 does (12 h in the
// thesis; an hour is enough for ARW/VRW, not for bias instability at τ ≈ 10 min).
nlohmann::json demo_imu(const fs::path& out, const Context& ctx, std::string& summary) {
  const imu::SensorPreset preset = imu::mtx_preset("mtx-49A53G25");
  imu::SimulateOptions so;
  so.hours = 1.0;
  so.seed = ctx.seed;
  so.threads = ctx.threads;
  const imu::Recording rec = imu::simulate(preset, so);
  imu::CharacterizeOptions co;
  co.threads = ctx.threads;
  const imu::CharacterizeResult r = imu::characterize(rec, co);
  imu::write_characterization(out / "imu", r);
  nlohmann::json j = imu::characterization_json(r);
  std::string readings;
  for (const auto& c : r.channels) {
    if (c.kind != imu::ChannelKind::gyroscope && c.kind != imu::ChannelKind::accelerometer) continue;
    const auto u = imu::units::report_units(c.kind);
    for (const auto& m : preset.channels)
      if (m.name == c.name && c.noise.random_walk)
        readings += fmt::format("{}{} {:.4g} (preset {:.4g})", readings.empty() ? "" : ", ", c.name,
                                u.random_walk_from_si(*c.noise.random_walk), u.random_walk_from_si(m.white_density));
  }
  summary += fmt::format("- imu: simulated MTx-49A53G25, 1 h at 100 Hz, characterized; ARW (deg/sqrt(h)) / VRW (m/s/sqrt(h)): {} "
                         "→ imu/allan_gyroscope.svg, imu/summary.json\n",
                         readings);
  return j;
}

// Experiment 3 of Sec. 5.2 (132 m on the outdoor line) walked by simulated subject S3,
// localized with and without activity-switch updates.
nlohmann::json demo_pdr(const fs::path& out, const Context& ctx, std::string& summary) {
  pdr::SimulateOptions so;
  so.seed = ctx.seed;
  const pdr::Simulation sim = pdr::simulate_walk(pdr::scenario_preset("exp3"), pdr::subject_preset("S3"), so);
  const auto t0 = std::chrono::steady_clock::now();
  const pdr::Localization l = pdr::localize(sim.recording, sim.map);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const pdr::PathErrors zupt = pdr::path_errors(sim.truth, l.time, l.zupt), with = pdr::path_errors(sim.truth, l.time, l.smoothed);
  pdr::write_path_figure(out / "pdr-exp3.png",
                         pdr::PathFigure{fmt::format("Experiment 3, S3: {:.2f} cm/m ZUPT only, {:.2f} cm/m with updates", zupt.error_cm_per_m,
                                                     with.error_cm_per_m),
                                         sim.truth.position, l.zupt, l.smoothed, 0, 1});
  summary += fmt::format("- pdr: simulated experiment 3 (outdoor line, {:.0f} m, subject S3, five units at 100 Hz); {} activity "
                         "switches, {} position updates; path error {:.2f} cm/m with ZUPT only, {:.2f} cm/m with updates "
                         "(localized in {:.0f} ms) → pdr-exp3.png\n",
                         zupt.path_length_m, l.activities.switches.size(), l.smoother.updates.size(), zupt.error_cm_per_m,
                         with.error_cm_per_m, ms);
  return {{"path_length_m", zupt.path_length_m}, {"error_cm_per_m_without_updates", zupt.error_cm_per_m},
          {"error_cm_per_m_with_updates", with.error_cm_per_m}, {"switches", l.activities.switches.size()},
          {"updates", l.smoother.updates.size()}, {"figure", "pdr-exp3.png"}};
}

void run_demo(const fs::path& out, const Context& ctx) {
  fs::create_directories(out);
  std::string summary = "# isense demo\n\nEvery capability on its embedded default:\n\n";
  nlohmann::json j;
  j["map"] = demo_map(out, summary);
  j["sonar"] = demo_sonar(out, ctx, summary);
  j["imu"] = demo_imu(out, ctx, summary);
  j["har"] = demo_har(out, ctx, summary);
  j["pdr"] = demo_pdr(out, ctx, summary);
  j["seed"] = ctx.seed;
  core::write_file_atomic(out / "summary.md", summary);
  core::write_file_atomic(out / "summary.json", j.dump(2) + "\n");
  if (ctx.json) print_json(j);
  else std::cout << summary << "\nOutputs in " << out.string() << "/\n";
}

}  // namespace

void register_demo(CLI::App& root, Context& ctx) {
  auto* demo = root.add_subcommand("demo", "Run every capability on embedded defaults; outputs in --out");
  auto out = std::make_shared<std::string>("out/demo");
  demo->add_option("--out", *out, "Output directory")->capture_default_str();
  on_run(demo, ctx, [out, &ctx] { run_demo(*out, ctx); });
}

}  // namespace isense::cli
