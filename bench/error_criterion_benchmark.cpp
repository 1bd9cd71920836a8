// The point-set error criterion E(P,Q) of thesis Eq. (2.2) on 10³ and 10⁵ uniformly
// random 2-D points per set, one thread. No peer; target: under 0.1 s at 10⁵ × 10⁵.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

#include "isense/core/error_criterion.hpp"

namespace {

/// SplitMix64 → uniform doubles in [0, 1): fixed sets on every platform.
struct SplitMix64 {
  std::uint64_t state;
  double uniform() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
};

isense::core::PointSet uniform_points(Eigen::Index n, std::uint64_t seed) {
  SplitMix64 rng{seed};
  isense::core::PointSet p(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) p.row(i) << rng.uniform(), rng.uniform();
  return p;
}

void register_size(const char* name, Eigen::Index n) {
  benchmark::RegisterBenchmark(name, [n](benchmark::State& state) {
    const isense::core::PointSet p = uniform_points(n, 11), q = uniform_points(n, 12);
    isense::core::ErrorCriterionOptions options;
    options.threads = 1;
    double error = 0.0;
    for (auto _ : state) {
      // DoNotOptimize on a const object: with Debian's Google Benchmark 1.7.1 and GCC 12
      // its read-write form ("+m,r") on a double left garbage in the double.
      const isense::core::ErrorCriterionResult result = isense::core::error_criterion(p, q, options);
      benchmark::DoNotOptimize(result);
      error = result.error;
    }
    state.counters["error"] = error;
  })->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

int main(int argc, char** argv) {
  register_size("error-criterion-1e3", 1000);
  register_size("error-criterion-1e5", 100000);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
