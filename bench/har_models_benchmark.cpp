// One 10-fold P-fold run (thesis Sec. 4.5.2: 10 fits on 8,208 and predictions of 912 of
// 9,120 vectors) per classifier, on a 19-class 30-feature synthetic set in [0, 1] shaped
// like the thesis's scaled PCA features. Reports the run's accuracy as a counter.
#include <benchmark/benchmark.h>

#include <memory>

#include "../tests/har/models_synthetic.hpp"
#include "isense/har/bdm.hpp"
#include "isense/har/dtw.hpp"
#include "isense/har/knn.hpp"
#include "isense/har/lsm.hpp"
#include "isense/har/rba.hpp"

namespace {

using isense::har::ClassifierOptions;
namespace t = isense::har::testing;

constexpr int kFolds = 10;

const t::LabelledSet& synthetic_set() {
  // 480 vectors per activity (Sec. 4.2), 30 features; the spread puts LSM near 99%, DTW₁
  // near 78% and DTW₂ near 72%: harder than the real data for DTW₂ pruning.
  static const t::LabelledSet set = t::pca_like_set(19, 480, 30, 0.3, 2011);
  return set;
}

template <class Model>
void pfold_run(benchmark::State& state) {
  const t::LabelledSet& set = synthetic_set();
  std::vector<t::LabelledSet> train, test;
  for (int f = 0; f < kFolds; ++f) {
    train.push_back(t::fold_rows(set, kFolds, f, false));
    test.push_back(t::fold_rows(set, kFolds, f, true));
  }
  double correct = 0.0;
  for (auto _ : state) {
    correct = 0.0;
    for (int f = 0; f < kFolds; ++f) {
      Model model{ClassifierOptions{}};
      model.fit(train[std::size_t(f)].X, train[std::size_t(f)].y, 19);
      const Eigen::VectorXi pred = model.predict(test[std::size_t(f)].X);
      correct += static_cast<double>((pred.array() == test[std::size_t(f)].y.array()).count());
    }
  }
  state.counters["accuracy"] = correct / static_cast<double>(set.X.rows());
}

}  // namespace

BENCHMARK(pfold_run<isense::har::Bdm>)->Name("har-bdm-pfold-synthetic")->Unit(benchmark::kMillisecond);
BENCHMARK(pfold_run<isense::har::Rba>)->Name("har-rba-pfold-synthetic")->Unit(benchmark::kMillisecond);
BENCHMARK(pfold_run<isense::har::Lsm>)->Name("har-lsm-pfold-synthetic")->Unit(benchmark::kMillisecond);
BENCHMARK(pfold_run<isense::har::Knn>)->Name("har-knn-pfold-synthetic")->Unit(benchmark::kMillisecond);
BENCHMARK(pfold_run<isense::har::Dtw1>)->Name("har-dtw1-pfold-synthetic")->Unit(benchmark::kMillisecond);
BENCHMARK(pfold_run<isense::har::Dtw2>)
    ->Name("har-dtw2-pfold-synthetic")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

BENCHMARK_MAIN();
