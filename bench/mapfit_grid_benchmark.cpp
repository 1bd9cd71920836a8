// Issue target: the full 1,296-sample grid for the snake (Table 2.3: 6⁴ samples of α, β,
// γ, κ in [0, 7.2]) under 15 s on two cores.
//
//   snake-grid-1296-2threads   optim::grid_search over one map (the thesis room's DM map),
//                              objective E(snake, laser map) as `isense map tune`; every
//                              sample a full thesis fit (250 iterations, E every iteration).
//                              Two worker threads, whatever ISENSE_THREADS says.
#include <benchmark/benchmark.h>

#include <limits>
#include <stdexcept>

#include "isense/core/error_criterion.hpp"
#include "isense/mapfit/snake.hpp"
#include "isense/optim/grid_search.hpp"
#include "isense/sonar/arc_map.hpp"
#include "isense/sonar/reproduction.hpp"
#include "isense/sonar/techniques.hpp"

namespace {

using namespace isense;

void BM_snake_grid(benchmark::State& state) {
  const sonar::SonarRun run = sonar::simulate_run("thesis-room", {}, {}, {}, 20110701);
  const core::PointSet dm = sonar::process_arc_map(sonar::build_arc_map(run.echoes), sonar::Method::dm).world;
  const optim::Objective f = [&](const Eigen::VectorXd& p) {
    mapfit::SnakeOptions o;
    o.alpha = p[0], o.beta = p[1], o.gamma = p[2], o.kappa = p[3];
    try {
      return core::error_criterion(mapfit::fit_snake(dm, o).points, run.laser).error;
    } catch (const std::invalid_argument&) {
      return std::numeric_limits<double>::infinity();
    }
  };
  optim::GridSearchOptions g;
  g.lower = Eigen::Vector4d::Zero();
  g.upper = Eigen::Vector4d::Constant(7.2);
  g.counts.assign(4, 6);
  g.threads = 2;
  g.progress = false;
  for (auto _ : state) {
    const auto r = optim::grid_search(f, g);
    state.counters["best_error_m"] = r.best_value;
    state.counters["evaluations"] = static_cast<double>(r.evaluations);
  }
}
BENCHMARK(BM_snake_grid)->Name("snake-grid-1296-2threads")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
