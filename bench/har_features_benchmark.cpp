// The 1,170 features of thesis Sec. 4.3 for all 9,120 segments of the Daily and Sports
// Activities data, on segments already in memory. Target: under 2 s on one core.
// The segments are the full data (full_data_path()) when present, else the embedded
// 304-segment subset replicated 30 times (same count, real signals). No peer.
// Loading is timed too: the embedded subset, and the full data when present.
#include <benchmark/benchmark.h>

#include <string>

#include "isense/har/dataset.hpp"
#include "isense/har/features.hpp"

namespace {

using isense::har::Dataset;

constexpr std::size_t kFullSize = 9120;  // 19 activities x 8 subjects x 60 segments

/// 9,120 real segments, loaded once.
const Dataset& segments(std::string* origin) {
  static std::string from;
  static const Dataset data = [] {
    const auto full = isense::har::full_data_path();
    if (!full.empty()) {
      from = "full data " + full.string();
      return isense::har::load_dataset(full);
    }
    const Dataset subset = isense::har::load_dataset(isense::har::embedded_data_path());
    from = "embedded subset x " + std::to_string(kFullSize / subset.size());
    Dataset out;
    while (out.size() + subset.size() <= kFullSize) {
      out.signals.insert(out.signals.end(), subset.signals.begin(), subset.signals.end());
      out.activity.insert(out.activity.end(), subset.activity.begin(), subset.activity.end());
      out.subject.insert(out.subject.end(), subset.subject.begin(), subset.subject.end());
      out.segment.insert(out.segment.end(), subset.segment.begin(), subset.segment.end());
      out.source.insert(out.source.end(), subset.source.begin(), subset.source.end());
    }
    return out;
  }();
  if (origin) *origin = from;
  return data;
}

void features_all_segments(benchmark::State& state, unsigned threads) {
  std::string origin;
  const Dataset& data = segments(&origin);
  for (auto _ : state) {
    Eigen::MatrixXd X = isense::har::extract_features(data, threads);
    benchmark::DoNotOptimize(X.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(data.size()));
  state.counters["segments"] = static_cast<double>(data.size());
  state.SetLabel(origin);
}
// Family names for scripts/run-bench.sh (no "/" in them).
const bool kRegistered = [] {
  for (unsigned t : {1u, 2u})
    benchmark::RegisterBenchmark(t == 1 ? "har-features-9120-1thread" : "har-features-9120-2threads",
                                 [t](benchmark::State& s) { features_all_segments(s, t); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  return true;
}();

void BM_FeaturesOneSegment(benchmark::State& state) {
  const Dataset& data = segments(nullptr);
  for (auto _ : state) {
    Eigen::VectorXd f = isense::har::extract_features(data.signals[0]);
    benchmark::DoNotOptimize(f.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FeaturesOneSegment)->Name("har-features-one-segment")->Unit(benchmark::kMicrosecond);

void BM_LoadEmbeddedSubset(benchmark::State& state) {
  std::size_t n = 0;
  for (auto _ : state) n = isense::har::load_dataset(isense::har::embedded_data_path()).size();
  state.counters["segments"] = static_cast<double>(n);
}
BENCHMARK(BM_LoadEmbeddedSubset)->Name("har-load-embedded")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LoadFullData(benchmark::State& state) {
  const auto full = isense::har::full_data_path();
  if (full.empty()) {
    state.SkipWithError("full data not found ($ISENSE_DSA_DIR or ../shared/data/daily-sports-activities)");
    for (auto _ : state) {
    }
    return;
  }
  std::size_t n = 0;
  for (auto _ : state) n = isense::har::load_dataset(full).size();
  state.counters["segments"] = static_cast<double>(n);
}
BENCHMARK(BM_LoadFullData)->Name("har-load-full")->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
