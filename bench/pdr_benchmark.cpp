// Issue target: one hour of five units at 100 Hz localized in under 1 s on one core.
//
//   pdr-localize-1h   localize() on a simulated hour (laps of the 24 m × 13 m rectangle,
//                     exp5's map, S3): orientation check, stance on both feet, ZUPT,
//                     heading, activities, switches and the forward–backward smoother.
//                     Simulation and CSV reading are outside the timing.
#include <benchmark/benchmark.h>

#include "isense/pdr/localize.hpp"
#include "isense/pdr/scenario.hpp"
#include "isense/pdr/simulator.hpp"

namespace {

using namespace isense::pdr;

const Simulation& hour() {
  static const Simulation sim = [] {
    Scenario sc = scenario_preset("exp5");
    const std::vector<Leg> lap = sc.legs;
    // exp5 is three laps (222 m, ≈ 3 min); repeat its laps to an hour of walking.
    while (planned_length(sc) < 1.3 * 3600.0) sc.legs.insert(sc.legs.end(), lap.begin(), lap.end());
    sc.name = "exp5-hour";
    return simulate_walk(sc, subject_preset("S3"));
  }();
  return sim;
}

void BM_localize_hour(benchmark::State& state) {
  const Simulation& sim = hour();
  for (auto _ : state) {
    const Localization l = localize(sim.recording, sim.map);
    benchmark::DoNotOptimize(l.smoothed.data());
    state.counters["updates"] = static_cast<double>(l.smoother.updates.size());
  }
  state.counters["samples"] = static_cast<double>(sim.recording.at(BodyUnit::kRightFoot).size());
  state.counters["hours"] = sim.duration_s / 3600.0;
}
BENCHMARK(BM_localize_hour)->Name("pdr-localize-1h")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
