// `isense map reproduce`: Tables 2.2 and 2.4–2.6 on the simulated thesis room. It lives in
// the CLI because it spans sonar (the maps), mapfit (the curves) and optim (the tuning),
// and the CLI is the one layer that may depend on all of them.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>

#include "cli_common.hpp"
#include "isense/core/atomic_file.hpp"
#include "isense/core/error_criterion.hpp"
#include "isense/mapfit/snake.hpp"
#include "isense/mapfit/som.hpp"
#include "isense/optim/grid_search.hpp"
#include "isense/optim/pso.hpp"
#include "isense/sonar/reproduction.hpp"
#include "isense/sonar/scene.hpp"
#include "isense/sonar/techniques.hpp"

namespace isense::cli {
namespace {

using namespace isense::mapfit;

struct MapfitReproductionOptions {
  std::uint64_t seed = 20110701;
  int grid_counts = 6;       ///< samples per parameter: 6⁴ = 1,296 (Table 2.3)
  int pso_particles = 20;    ///< Table 2.3
  int pso_iterations = 20;   ///< Table 2.3
  unsigned threads = 0;
  std::filesystem::path figures_dir;  ///< snake_<k>.png, som_<k>.png; empty = none
  std::string figure_link;            ///< the same folder as the markdown links it
};

constexpr int kMaps = 9;  // k = 0 (laser) … 8 (Table 2.1)

struct Maps {
  std::array<core::PointSet, kMaps> m;  // M_0 … M_8
  double pixel = 1;                      // the snake grid's resolution on M_0 (the tables' unit)
};

Maps build_maps(std::uint64_t seed) {
  Maps maps;
  const auto run = sonar::simulate_run("thesis-room", {}, {}, {}, seed);
  const auto arc_map = sonar::build_arc_map(run.echoes);
  sonar::ProcessOptions po;
  po.seed = seed;
  maps.m[0] = run.laser;
  for (int k = 1; k < kMaps; ++k) maps.m[k] = sonar::process_arc_map(arc_map, sonar::kAllMethods[k - 1], po).world;
  SnakeOptions grid_only;  // the potential's grid is all that is needed here
  grid_only.iterations = 0;
  maps.pixel = fit_snake(run.laser, grid_only).grid.resolution;
  return maps;
}

struct Fit {
  core::PointSet curve;
  double seconds = 0, seconds_distance_map = 0;
};

// One curve on map k with parameters p; the SOM's pixel is the snake grid's.
Fit fit(bool snake, const core::PointSet& points, const Eigen::VectorXd& p, double pixel, std::uint64_t seed) {
  if (snake) {
    SnakeOptions o;
    o.alpha = p[0], o.beta = p[1], o.gamma = p[2], o.kappa = p[3];
    const auto r = fit_snake(points, o);
    return {r.points, r.seconds, r.seconds_distance_map};
  }
  SomOptions o;
  o.lambda0 = p[0], o.sigma0 = p[1], o.k_lambda = p[2], o.k_sigma = p[3];
  o.units_per_pixel = pixel;
  o.seed = seed;
  const auto r = fit_som(points, o);
  return {r.curve, r.seconds, 0.0};
}

// Sec. 2.3: "the average error between the fitted curves and the absolute reference".
double objective(bool snake, const Maps& maps, const Eigen::VectorXd& p, std::uint64_t seed) {
  try {
    double sum = 0;
    for (int k = 0; k < kMaps; ++k) {
      if (maps.m[k].rows() == 0) continue;
      sum += core::error_criterion(fit(snake, maps.m[k], p, maps.pixel, seed).curve, maps.m[0]).error;
    }
    return sum / kMaps;
  } catch (const std::invalid_argument&) {
    return std::numeric_limits<double>::infinity();  // e.g. γ = 0: not a valid snake
  }
}

struct Tuned {
  Eigen::VectorXd grid, pso;
  double grid_value = 0, pso_value = 0, seconds = 0;
};

Tuned tune(bool snake, const Maps& maps, const MapfitReproductionOptions& o) {
  const Eigen::Vector4d lower = Eigen::Vector4d::Zero();
  const Eigen::Vector4d upper = snake ? Eigen::Vector4d::Constant(7.2) : Eigen::Vector4d(0.5, 20.0, 1.0, 1.0);
  const Eigen::Vector4d noise = snake ? Eigen::Vector4d::Constant(0.2) : Eigen::Vector4d(0.01, 0.4, 0.02, 0.02);
  const auto f = [&](const Eigen::VectorXd& p) { return objective(snake, maps, p, o.seed); };
  const auto t0 = std::chrono::steady_clock::now();
  optim::GridSearchOptions g;
  g.lower = lower;
  g.upper = upper;
  g.counts.assign(4, o.grid_counts);
  g.threads = o.threads;
  g.progress_label = snake ? "snake grid" : "SOM grid";
  const auto gr = optim::grid_search(f, g);
  optim::PsoOptions p;
  p.lower = lower;
  p.upper = upper;
  p.particles = o.pso_particles;
  p.iterations = o.pso_iterations;
  p.init = optim::PsoInit::kAroundPoint;
  p.init_center = gr.best_point;
  p.init_std = noise;
  p.seed = o.seed;
  p.threads = o.threads;
  p.progress_label = snake ? "snake PSO" : "SOM PSO";
  const auto pr = optim::pso(f, p);
  Tuned t{gr.best_point, pr.best_value < gr.best_value ? pr.best_point : gr.best_point, gr.best_value,
          std::min(pr.best_value, gr.best_value), 0};
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return t;
}

struct Errors {
  std::array<std::array<double, 3>, kMaps> e{};  // E(S_k−M0), E(S_k−S0), E(S_k−M_k), pixels
  std::array<Fit, kMaps> fits;
};

Errors errors(bool snake, const Maps& maps, const Eigen::VectorXd& p, std::uint64_t seed) {
  Errors r;
  for (int k = 0; k < kMaps; ++k) {
    // Table 2.6's times: the median of three identical fits, so one scheduling hiccup
    // does not make the table.
    std::array<Fit, 3> runs;
    for (auto& f : runs) f = fit(snake, maps.m[k], p, maps.pixel, seed);
    std::sort(runs.begin(), runs.end(), [](const Fit& a, const Fit& b) { return a.seconds < b.seconds; });
    r.fits[k] = runs[1];
  }
  for (int k = 0; k < kMaps; ++k) {
    const auto& s = r.fits[k].curve;
    r.e[k] = {core::error_criterion(s, maps.m[0]).error / maps.pixel, core::error_criterion(s, r.fits[0].curve).error / maps.pixel,
              core::error_criterion(s, maps.m[k]).error / maps.pixel};
  }
  return r;
}

std::string label(int k) { return k == 0 ? "laser" : std::string(sonar::method_label(sonar::kAllMethods[k - 1])); }

std::string error_table(const char* title, const Errors& snake, const Errors& som) {
  std::string s = fmt::format("### {}\n\n| k | method | snake E(S−M₀) | E(S−S₀) | E(S−M_k) | SOM E(S−M₀) | E(S−S₀) | E(S−M_k) |\n"
                              "|---|---|---|---|---|---|---|---|\n", title);
  for (int k = 0; k < kMaps; ++k)
    s += fmt::format("| {} | {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} |\n", k, label(k), snake.e[k][0], snake.e[k][1],
                     snake.e[k][2], som.e[k][0], som.e[k][1], som.e[k][2]);
  return s + "\n";
}

/// The three findings of Sec. 2.4 the issue asks to check, computed from the tables.
std::string findings(const Maps& maps, const Errors& snake_grid, const Errors& snake_pso, const Errors& som_grid,
                     const Errors& som_pso) {
  // What keeps E(S₀ − M₀) above the thesis's 1.07 px: laser points a closed curve around
  // the room cannot reach, i.e. those on the cylinder inside the room.
  const sonar::Scene room = sonar::thesis_room();
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < maps.m[0].rows(); ++i) {
    bool on_cylinder = false;
    for (const auto& c : room.cylinders)
      on_cylinder = on_cylinder || (maps.m[0].row(i).transpose() - c.center).norm() < c.radius + 0.05;
    if (!on_cylinder) keep.push_back(i);
  }
  core::PointSet walls(static_cast<Eigen::Index>(keep.size()), 2);
  for (std::size_t j = 0; j < keep.size(); ++j) walls.row(static_cast<Eigen::Index>(j)) = maps.m[0].row(keep[j]);
  const double e0_walls = core::error_criterion(snake_pso.fits[0].curve, walls).error / maps.pixel;
  auto count_better = [](const Errors& a, const Errors& b) {
    int n = 0;
    for (int k = 1; k < kMaps; ++k) n += a.e[k][0] < b.e[k][0];
    return n;
  };
  auto mean_e = [](const Errors& a) {
    double m = 0;
    for (int k = 1; k < kMaps; ++k) m += a.e[k][0];
    return m / (kMaps - 1);
  };
  return fmt::format(
      "## Findings of Sec. 2.4 on our data\n\n"
      "- **E(S₀ − M₀) ≈ 1 px (thesis 1.07 px):** ours is {:.2f} px (grid) and {:.2f} px (PSO). The gap is the "
      "cylinder inside the room: its {} laser points are up to a metre from any closed curve around the walls. "
      "Without them the PSO snake's error is {:.2f} px. The rest is the rounded corners, the cater-corner opening "
      "and the edge step, which the snake's bending stiffness bridges.\n"
      "- **Snakes beat SOMs for most techniques:** E(S_k − M₀) is lower for the snake on {} of 8 maps with grid "
      "parameters and on {} of 8 with PSO parameters.\n"
      "- **PSO after grid sampling lowers the SOM errors:** the SOM's mean E(S_k − M₀) over the eight techniques goes "
      "from {:.2f} px (grid) to {:.2f} px (PSO), lower on {} of 8 maps. For the snake it goes from {:.2f} to {:.2f} px. "
      "PSO only lowers the *objective*, the mean over k = 0…8, so individual maps can get worse.\n\n",
      snake_grid.e[0][0], snake_pso.e[0][0], maps.m[0].rows() - walls.rows(), e0_walls, count_better(snake_grid, som_grid),
      count_better(snake_pso, som_pso), mean_e(som_grid), mean_e(som_pso), count_better(som_pso, som_grid), mean_e(snake_grid),
      mean_e(snake_pso));
}

std::string reproduce_mapfit(const MapfitReproductionOptions& o) {
  const Maps maps = build_maps(o.seed);
  const Tuned ts = tune(true, maps, o), tm = tune(false, maps, o);
  const Errors snake_grid = errors(true, maps, ts.grid, o.seed), snake_pso = errors(true, maps, ts.pso, o.seed);
  const Errors som_grid = errors(false, maps, tm.grid, o.seed), som_pso = errors(false, maps, tm.pso, o.seed);
  std::string s = fmt::format(
      "# Chapter 2 (part 2) reproduction: snakes and SOMs on the thesis room's maps\n\n"
      "Generated by `isense map reproduce` (seed {}, grid {}⁴ = {} samples, PSO {} particles × {} iterations started "
      "around the grid's best). Maps: the simulated thesis room's laser map (k = 0) and the eight techniques' maps "
      "(docs/results/sonar.md). Errors in pixels of the snake's 525-cell grid ({:.2f} mm). The objective is the mean over "
      "k of E(S_k − M₀) (Sec. 2.3).\n\n",
      o.seed, o.grid_counts, o.grid_counts * o.grid_counts * o.grid_counts * o.grid_counts, o.pso_particles, o.pso_iterations,
      maps.pixel * 1e3);
  s += fmt::format(
      "## Table 2.2: best parameters\n\n| search | α | β | γ | κ | λ(0) | σ(0) | k_λ | k_σ |\n|---|---|---|---|---|---|---|---|---|\n"
      "| thesis (i) uniform sampling | 4.20 | 0.60 | 0.60 | 1.80 | 0.03 | 2.59 | 0.83 | 0.76 |\n"
      "| thesis (ii) PSO | 4.58 | 1.23 | 0.98 | 1.72 | 0.02 | 2.85 | 0.90 | 0.76 |\n"
      "| ours (i) grid | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.3f} | {:.2f} | {:.2f} | {:.2f} |\n"
      "| ours (ii) PSO | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.3f} | {:.2f} | {:.2f} | {:.2f} |\n\n"
      "Mean E(S_k − M₀) at the optimum (pixels): snake grid {:.2f}, PSO {:.2f}; SOM grid {:.2f}, PSO {:.2f}. "
      "Tuning took {:.0f} s (snake) and {:.0f} s (SOM).\n\n",
      ts.grid[0], ts.grid[1], ts.grid[2], ts.grid[3], tm.grid[0], tm.grid[1], tm.grid[2], tm.grid[3], ts.pso[0], ts.pso[1], ts.pso[2],
      ts.pso[3], tm.pso[0], tm.pso[1], tm.pso[2], tm.pso[3], ts.grid_value / maps.pixel, ts.pso_value / maps.pixel,
      tm.grid_value / maps.pixel, tm.pso_value / maps.pixel, ts.seconds, tm.seconds);
  s += "## Tables 2.4 and 2.5: errors (pixels)\n\nThe thesis's E(S₀ − M₀) is 1.07 px.\n\n";
  s += error_table("Table 2.4: grid-sampled parameters", snake_grid, som_grid);
  s += error_table("Table 2.5: PSO parameters", snake_pso, som_pso);
  s += findings(maps, snake_grid, snake_pso, som_grid, som_pso);
  s += "## Table 2.6: map points and times (grid parameters)\n\n| k | method | map points | distance map (s) | snake fit (s) | SOM (s) |\n"
       "|---|---|---|---|---|---|\n";
  for (int k = 0; k < kMaps; ++k)
    s += fmt::format("| {} | {} | {} | {:.4f} | {:.4f} | {:.4f} |\n", k, label(k), maps.m[k].rows(), snake_grid.fits[k].seconds_distance_map,
                     snake_grid.fits[k].seconds, som_grid.fits[k].seconds);
  double snake_total = 0, som_total = 0, som_points = 0;
  for (int k = 0; k < kMaps; ++k) {
    snake_total += snake_grid.fits[k].seconds;
    som_total += som_grid.fits[k].seconds;
    som_points += static_cast<double>(maps.m[k].rows());
  }
  s += fmt::format("\nMedian of three fits each, one thread. Ours: {:.1f} ms per snake fit and {:.1f} µs per map point for "
                   "the SOM on average; the thesis's MATLAB (1.8 GHz dual core) took ≈ 93 s per snake fit and 64 ms per map "
                   "point for the SOM.\n",
                   1e3 * snake_total / kMaps, 1e6 * som_total / som_points);
  if (!o.figures_dir.empty()) {
    s += "\n## Figures (PSO parameters)\n\n";
    for (int k = 0; k < kMaps; ++k) {
      sonar::write_map_figure(o.figures_dir / fmt::format("snake_{}.png", k),
                              fmt::format("Snake on {} (E(S−M0) = {:.2f} px)", label(k), snake_pso.e[k][0]), maps.m[k], {},
                              snake_pso.fits[k].curve);
      sonar::write_map_figure(o.figures_dir / fmt::format("som_{}.png", k),
                              fmt::format("SOM on {} (E(S−M0) = {:.2f} px)", label(k), som_pso.e[k][0]), maps.m[k], {},
                              som_pso.fits[k].curve);
      s += fmt::format("{}: ![snake]({}/snake_{}.png) ![SOM]({}/som_{}.png)\n\n", label(k), o.figure_link, k, o.figure_link, k);
    }
  }
  return s;
}

}  // namespace

void register_map_reproduce(CLI::App* map, Context& ctx) {
  auto o = std::make_shared<MapfitReproductionOptions>();
  auto out = std::make_shared<std::string>("docs/results/mapfit.md");
  auto* re = map->add_subcommand("reproduce", "Tables 2.2, 2.4-2.6: snakes and SOMs on the thesis room's maps, tuned by grid and PSO");
  re->add_option("--out", *out, "Markdown report; figures go to a folder named after it")->capture_default_str();
  re->add_option("--grid-counts", o->grid_counts, "Grid samples per parameter (6 → 1,296)")->check(CLI::Range(1, 20))->capture_default_str();
  re->add_option("--particles", o->pso_particles, "PSO particles")->check(CLI::Range(1, 1000))->capture_default_str();
  re->add_option("--iterations", o->pso_iterations, "PSO iterations")->check(CLI::Range(0, 1000))->capture_default_str();
  on_run(re, ctx, [o, out, &ctx] {
    o->seed = ctx.seed;
    o->threads = ctx.threads;
    const std::filesystem::path md(*out);
    o->figures_dir = md.parent_path() / md.stem();
    o->figure_link = md.stem().string();
    std::filesystem::create_directories(o->figures_dir);
    const std::string report = reproduce_mapfit(*o);
    core::write_file_atomic(*out, report);
    if (ctx.json) print_json({{"out", *out}});
    else std::cout << report;
  });
}

}  // namespace isense::cli
