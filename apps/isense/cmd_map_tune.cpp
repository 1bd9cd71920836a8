// `isense map tune`: parameters of a snake or SOM fit chosen by uniform grid sampling, PSO,
// or PSO started around the grid's best (Sec. 2.2.4, Table 2.2), minimising E(curve, reference).
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "map_common.hpp"
#include "isense/core/csv.hpp"
#include "isense/core/error_criterion.hpp"
#include "isense/core/parallel.hpp"
#include "isense/mapfit/snake.hpp"
#include "isense/mapfit/som.hpp"
#include "isense/optim/grid_search.hpp"
#include "isense/optim/pso.hpp"

namespace isense::cli {
namespace {

struct TuneArgs {
  std::string model, points, reference, search = "grid+pso";
  int grid_counts = 6;          ///< 6⁴ = 1,296 samples (Table 2.3)
  int particles = 20, iterations = 20;  ///< Table 2.3
  std::string evaluate;  ///< CSV of parameter rows to evaluate instead of searching
};

struct Space {
  std::vector<std::string> names;
  Eigen::VectorXd lower, upper, noise;  ///< noise: std of the PSO start around the grid's best
};

// Snake: Table 2.2's values (4.20, 0.60, 0.60, 1.80) are all centres of six 1.2-wide cells
// of [0, 7.2], so that is the thesis's grid; the start noise is Sec. 2.3's 0.2. SOM: the
// thesis's PSO ranges λ(0) ∈ [0, 0.5], σ(0) ∈ [0, 20], k_λ, k_σ ∈ [0, 1] and noise
// 0.01, 0.4, 0.02, 0.02.
Space space_of(const std::string& model) {
  Space s;
  if (model == "snake") {
    s.names = {"alpha", "beta", "gamma", "kappa"};
    s.lower = Eigen::Vector4d::Zero();
    s.upper = Eigen::Vector4d::Constant(7.2);
    s.noise = Eigen::Vector4d::Constant(0.2);
  } else {
    s.names = {"lambda0", "sigma0", "k_lambda", "k_sigma"};
    s.lower = Eigen::Vector4d::Zero();
    s.upper = Eigen::Vector4d(0.5, 20.0, 1.0, 1.0);
    s.noise = Eigen::Vector4d(0.01, 0.4, 0.02, 0.02);
  }
  return s;
}

// E(curve(points; p), reference); a fit that fails for a parameter set (e.g. γ at 0) is
// +∞, so the search steps over it instead of stopping.
optim::Objective objective(const std::string& model, const core::PointSet& points, const core::PointSet& reference,
                           unsigned long long seed) {
  const double pixel = som_pixel(points);
  return [=](const Eigen::VectorXd& p) {
    try {
      if (model == "snake") {
        mapfit::SnakeOptions o;
        o.alpha = p[0], o.beta = p[1], o.gamma = p[2], o.kappa = p[3];
        return core::error_criterion(mapfit::fit_snake(points, o).points, reference).error;
      }
      mapfit::SomOptions o;
      o.lambda0 = p[0], o.sigma0 = p[1], o.k_lambda = p[2], o.k_sigma = p[3];
      o.seed = seed;
      o.units_per_pixel = pixel;
      return core::error_criterion(mapfit::fit_som(points, o).curve, reference).error;
    } catch (const std::invalid_argument&) {
      return std::numeric_limits<double>::infinity();
    }
  };
}

nlohmann::json params_json(const Space& s, const Eigen::VectorXd& p) {
  nlohmann::json j;
  for (std::size_t i = 0; i < s.names.size(); ++i) j[s.names[i]] = p[static_cast<Eigen::Index>(i)];
  return j;
}

/// --evaluate: the objective at each row of a CSV of parameter vectors (the search's own
/// objective, for external optimisers such as bench/peers/pso_pyswarms.py), in parallel.
void run_evaluate(const TuneArgs& a, const Context& ctx, const Space& s, const optim::Objective& f) {
  const core::CsvTable t = core::read_csv(a.evaluate, s.names.size());
  std::vector<double> values(static_cast<std::size_t>(t.values.rows()));
  core::parallel_for(values.size(), [&](std::size_t i) {
    values[i] = f(t.values.row(static_cast<Eigen::Index>(i)).transpose());
  }, ctx.threads);
  if (ctx.json) {
    print_json({{"model", a.model}, {"parameters", s.names}, {"values", values}});
    return;
  }
  for (const double v : values) std::cout << fmt::format("{:.17g}\n", v);
}

void run_tune(const TuneArgs& a, const Context& ctx) {
  const core::PointSet points = core::read_points_csv(a.points), reference = core::read_points_csv(a.reference);
  const Space s = space_of(a.model);
  const auto f = objective(a.model, points, reference, ctx.seed);
  if (!a.evaluate.empty()) return run_evaluate(a, ctx, s, f);
  nlohmann::json j = {{"model", a.model}, {"search", a.search}};
  Eigen::VectorXd best;
  double best_value = std::numeric_limits<double>::infinity();
  if (a.search != "pso") {
    optim::GridSearchOptions g;
    g.lower = s.lower;
    g.upper = s.upper;
    g.counts.assign(static_cast<std::size_t>(s.lower.size()), a.grid_counts);
    g.threads = ctx.threads;
    const auto r = optim::grid_search(f, g);
    best = r.best_point;
    best_value = r.best_value;
    j["grid"] = {{"best", params_json(s, r.best_point)}, {"error", r.best_value}, {"evaluations", r.evaluations}, {"seconds", r.seconds}};
  }
  if (a.search != "grid") {
    optim::PsoOptions p;
    p.lower = s.lower;
    p.upper = s.upper;
    p.particles = a.particles;
    p.iterations = a.iterations;
    p.seed = ctx.seed;
    p.threads = ctx.threads;
    if (a.search == "grid+pso") {
      p.init = optim::PsoInit::kAroundPoint;
      p.init_center = best;
      p.init_std = s.noise;
    }
    const auto r = optim::pso(f, p);
    if (r.best_value < best_value) {
      best = r.best_point;
      best_value = r.best_value;
    }
    j["pso"] = {{"best", params_json(s, r.best_point)}, {"error", r.best_value}, {"evaluations", r.evaluations}, {"seconds", r.seconds},
                {"history", r.history}};
  }
  j["best"] = params_json(s, best);
  j["error"] = best_value;
  if (ctx.json) {
    print_json(j);
    return;
  }
  std::string params;
  for (std::size_t i = 0; i < s.names.size(); ++i) params += fmt::format(" {}={:.4g}", s.names[i], best[static_cast<Eigen::Index>(i)]);
  for (const char* stage : {"grid", "pso"})
    if (j.contains(stage))
      std::cout << fmt::format("{}: E = {:.6g} after {} fits in {:.1f} s\n", stage, j[stage]["error"].get<double>(),
                               j[stage]["evaluations"].get<std::size_t>(), j[stage]["seconds"].get<double>());
  std::cout << fmt::format("best {}:{} (E(curve, reference) = {:.6g})\n", a.model, params, best_value);
}

}  // namespace

void register_map_tune(CLI::App* map, Context& ctx) {
  auto a = std::make_shared<TuneArgs>();
  auto* tune = map->add_subcommand("tune", "Choose snake or SOM parameters by grid sampling and/or PSO (Sec. 2.2.4)");
  tune->add_option("--model", a->model, "snake or som")->check(CLI::IsMember({"snake", "som"}))->required();
  tune->add_option("--points", a->points, "Map points to fit (CSV x,y)")->required();
  tune->add_option("--reference", a->reference, "Reference points the fitted curve is scored against (e.g. the laser map)")->required();
  tune->add_option("--search", a->search, "grid, pso, or grid+pso (PSO started around the grid's best)")
      ->check(CLI::IsMember({"grid", "pso", "grid+pso"}))->capture_default_str();
  tune->add_option("--grid-counts", a->grid_counts, "Samples per parameter (6 → 1,296)")->check(CLI::Range(1, 50))->capture_default_str();
  tune->add_option("--particles", a->particles, "PSO particles")->check(CLI::Range(1, 10000))->capture_default_str();
  tune->add_option("--iterations", a->iterations, "PSO iterations")->check(CLI::Range(0, 10000))->capture_default_str();
  tune->add_option("--evaluate", a->evaluate,
                   "Only evaluate the objective at each row of this CSV (alpha,beta,gamma,kappa or "
                   "lambda0,sigma0,k_lambda,k_sigma); prints one value per row")->check(CLI::ExistingFile);
  on_run(tune, ctx, [a, &ctx] { run_tune(*a, ctx); });
}

}  // namespace isense::cli
