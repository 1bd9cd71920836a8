// PSO (optim::pso) speed and result distribution on standard test functions, and the
// input of the PySwarms peer (bench/peers/pso_pyswarms.py), which runs
// pyswarms.single.GlobalBestPSO with the same swarm, budget, box and seeds 1..20 and compares
// the distributions of the best values.
//
// Benchmarks (one thread, PsoOptions defaults otherwise: m1 = m2 = 2, inertia 0.9 → 0.4,
// |v| ≤ box width, reflecting boundary, zero initial velocity, uniform start in the box):
//   pso-rosenbrock-2d   Rosenbrock Σ 100 (x_{i+1} − x_i²)² + (1 − x_i)², min 0 at (1, …, 1)
//   pso-rosenbrock-4d
//   pso-sphere-4d       shifted sphere Σ (x_i − s_i)², s = (1.5, −2.5, 3.5, −0.5), min 0 at s
// Box [−5, 10]^d for all three (the usual Rosenbrock domain, e.g. Surjanovic & Bingham's
// test-function library): the optimum is off the box centre, so a swarm contracting to the
// centre gets no help. Budget 40 particles × 200 iterations (8,040 evaluations): the thesis's
// 20 × 20 (Table 2.3) leaves Rosenbrock far from its minimum. Each timed iteration uses the
// next seed of 1..20, so the time is that of the runs the peer compares.
//
// Environment (scripts/run-bench.sh conventions), written on every run (cheap, and never
// stale):
//   ISENSE_BENCH_OUTPUTS=DIR  DIR/<benchmark>.json  the set-up (box, particles, iterations,
//                                 inertia, …) and, for seeds 1..20, best_value and best_point
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "isense/core/atomic_file.hpp"
#include "isense/optim/pso.hpp"

namespace fs = std::filesystem;
using namespace isense;

namespace {

constexpr int kParticles = 40;
constexpr int kIterations = 200;
constexpr double kLower = -5.0, kUpper = 10.0;
constexpr int kSeeds = 20;  // seeds 1..kSeeds

double rosenbrock(const Eigen::VectorXd& x) {
  double s = 0.0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i], b = 1.0 - x[i];
    s += 100.0 * a * a + b * b;
  }
  return s;
}

const Eigen::Vector4d& sphere_shift() {
  static const Eigen::Vector4d s(1.5, -2.5, 3.5, -0.5);
  return s;
}

double shifted_sphere(const Eigen::VectorXd& x) { return (x - sphere_shift()).squaredNorm(); }

struct Problem {
  std::string name, function;
  int dim;
  optim::Objective f;
  Eigen::VectorXd optimum;
};

const std::vector<Problem>& problems() {
  static const std::vector<Problem> p = {
      {"pso-rosenbrock-2d", "rosenbrock", 2, rosenbrock, Eigen::VectorXd::Ones(2)},
      {"pso-rosenbrock-4d", "rosenbrock", 4, rosenbrock, Eigen::VectorXd::Ones(4)},
      {"pso-sphere-4d", "shifted-sphere", 4, shifted_sphere, sphere_shift()},
  };
  return p;
}

optim::PsoOptions options(int dim, std::uint64_t seed) {
  optim::PsoOptions o;
  o.lower = Eigen::VectorXd::Constant(dim, kLower);
  o.upper = Eigen::VectorXd::Constant(dim, kUpper);
  o.particles = kParticles;
  o.iterations = kIterations;
  o.seed = seed;
  o.threads = 1;
  o.progress = false;
  return o;
}

std::vector<double> to_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

/// Best values over seeds 1..kSeeds, and the outputs file of the peer.
nlohmann::json seed_runs(const Problem& p) {
  const optim::PsoOptions o = options(p.dim, 1);
  nlohmann::json runs = nlohmann::json::array();
  for (int s = 1; s <= kSeeds; ++s) {
    const optim::PsoResult r = optim::pso(p.f, options(p.dim, static_cast<std::uint64_t>(s)));
    runs.push_back({{"seed", s}, {"best_value", r.best_value}, {"best_point", to_vector(r.best_point)},
                    {"evaluations", r.evaluations}, {"seconds", r.seconds}});
  }
  return {{"benchmark", p.name}, {"function", p.function}, {"dim", p.dim},
          {"lower", to_vector(o.lower)}, {"upper", to_vector(o.upper)}, {"optimum", to_vector(p.optimum)},
          {"optimum_value", 0.0}, {"particles", o.particles}, {"iterations", o.iterations},
          {"m1", o.m1}, {"m2", o.m2}, {"inertia_start", o.inertia_start}, {"inertia_end", o.inertia_end},
          {"max_velocity_fraction", o.max_velocity_fraction}, {"boundary", "reflect"},
          {"initial_velocity", 0.0}, {"runs", runs}};
}

void BM_Pso(benchmark::State& state, const Problem* p) {
  int k = 0;
  optim::PsoResult r;
  std::vector<double> best;
  for (auto _ : state) {
    r = optim::pso(p->f, options(p->dim, static_cast<std::uint64_t>(1 + k % kSeeds)));
    benchmark::DoNotOptimize(r.best_value);
    if (k < kSeeds) best.push_back(r.best_value);
    ++k;
  }
  std::sort(best.begin(), best.end());
  state.counters["particles"] = kParticles;
  state.counters["iterations"] = kIterations;
  state.counters["evaluations"] = static_cast<double>(r.evaluations);
  state.counters["median_best_value"] = best.empty() ? 0.0 : best[best.size() / 2];  // of the seeds timed
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (const char* out = std::getenv("ISENSE_BENCH_OUTPUTS"))
      for (const Problem& p : problems())
        core::write_file_atomic(fs::path(out) / (p.name + ".json"), seed_runs(p).dump(1) + "\n");
  } catch (const std::exception& e) {
    std::cerr << "optim_benchmark: " << e.what() << "\n";
    return 1;
  }
  for (const Problem& p : problems())
    benchmark::RegisterBenchmark(p.name.c_str(), BM_Pso, &p)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
