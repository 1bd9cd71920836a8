// Timings of the learning code on thesis-sized problems (disabled by default; run with
// --gtest_also_run_disabled_tests --gtest_filter='*Timing*'). Real data when the full data
// set is found (full_data_path()), otherwise synthetic data of the same shape.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <random>

#include "isense/har/ann.hpp"
#include "isense/har/dataset.hpp"
#include "isense/har/feature_selection.hpp"
#include "isense/har/features.hpp"
#include "isense/har/lsm.hpp"
#include "isense/har/pca.hpp"
#include "isense/har/svm.hpp"

namespace isense::har {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// 19 classes × 480, `d` columns in [0, 1]: class means uniform, per-class spread 0.08.
void synthetic(int d, Eigen::MatrixXd& X, Eigen::VectorXi& y, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.2, 0.8);
  std::normal_distribution<double> g(0.0, 0.08);
  Eigen::MatrixXd means(kNumActivities, d);
  for (Eigen::Index i = 0; i < means.size(); ++i) means.data()[i] = u(rng);
  X.resize(kNumActivities * 480, d);
  y.resize(X.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    y[i] = static_cast<int>(i % kNumActivities);
    for (int j = 0; j < d; ++j) X(i, j) = means(y[i], j) + g(rng);
  }
}

/// 9,120 × 1,170 [0,1]-normalized features of the real data set, or synthetic ones.
struct Features {
  Eigen::MatrixXd X;
  Eigen::VectorXi y;
  bool real = false;
};
const Features& features_1170() {
  static const Features f = [] {
    Features r;
    const auto path = full_data_path();
    if (!path.empty()) {
      const auto t0 = std::chrono::steady_clock::now();
      const Dataset data = load_dataset(path);
      MinMaxScaler s;
      const Eigen::MatrixXd raw = extract_features(data);
      s.fit(raw);
      r.X = s.transform(raw);
      r.y = Eigen::Map<const Eigen::VectorXi>(data.activity.data(), static_cast<Eigen::Index>(data.activity.size()));
      r.real = true;
      std::printf("[timing] loaded %s: %zu segments, features in %.1f s\n", path.c_str(), data.size(), seconds_since(t0));
    } else {
      synthetic(kNumFeatures, r.X, r.y, 1);
    }
    return r;
  }();
  return f;
}

/// PCA to 30, optionally rescaled to [0,1] (as the pipeline does); one 10-fold split:
/// 8,208 / 912.
struct Split {
  Eigen::MatrixXd train, test;
  Eigen::VectorXi y_train, y_test;
};
Split pca30_split(bool rescale) {
  const auto& f = features_1170();
  const auto t0 = std::chrono::steady_clock::now();
  Pca pca;
  pca.fit(f.X, 30);
  std::printf("[timing] PCA %lld x %lld -> 30 (%s data): %.2f s\n", static_cast<long long>(f.X.rows()),
              static_cast<long long>(f.X.cols()), f.real ? "real" : "synthetic", seconds_since(t0));
  Eigen::MatrixXd Z = pca.transform(f.X);
  if (rescale) {
    MinMaxScaler s;
    s.fit(Z);
    Z = s.transform(Z);
  }
  Split sp;
  std::vector<int> tr, te;
  for (int i = 0; i < Z.rows(); ++i) (i % 10 == 3 ? te : tr).push_back(i);
  sp.train = Z(tr, Eigen::all);
  sp.test = Z(te, Eigen::all);
  sp.y_train = f.y(tr);
  sp.y_test = f.y(te);
  return sp;
}

double accuracy(const Eigen::VectorXi& p, const Eigen::VectorXi& y) {
  return static_cast<double>((p.array() == y.array()).count()) / static_cast<double>(y.size());
}

void svm_and_ann(bool rescale) {
  std::printf("[timing] PCA outputs %s\n", rescale ? "rescaled to [0,1]" : "as they are");
  const Split sp = pca30_split(rescale);
  for (const bool ovo : {false, true}) {
    ClassifierOptions o;
    o.svm_one_vs_one = ovo;
    Svm svm(o);
    auto t0 = std::chrono::steady_clock::now();
    svm.fit(sp.train, sp.y_train, kNumActivities);
    const double fit_s = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const Eigen::VectorXi p = svm.predict(sp.test);
    const double pred_s = seconds_since(t0);
    long long sv = 0;
    for (const int n : svm.training_summary().support_vectors) sv += n;
    std::printf("[timing] SVM %s fit %lld x 30: %.2f s (%lld SVs), predict %lld: %.3f s, accuracy %.2f %%\n",
                ovo ? "OvO" : "OvR", static_cast<long long>(sp.train.rows()), fit_s, sv,
                static_cast<long long>(sp.test.rows()), pred_s, 100 * accuracy(p, sp.y_test));
  }
  for (const unsigned long long seed : {1ull, 2ull, 3ull}) {
    ClassifierOptions o;
    o.seed = seed;
    Ann ann(o);
    ann.fit(sp.train, sp.y_train, kNumActivities);
    const auto& s = ann.training_summary();
    const Eigen::VectorXi p = ann.predict(sp.test);
    std::printf("[timing] ANN seed %llu: %d epochs (%s, E = %.4f) in %.2f s (%.2f ms/epoch), accuracy %.2f %%, "
                "unclassified %lld\n",
                seed, s.epochs, to_string(s.termination), s.final_error, s.seconds, 1e3 * s.seconds / s.epochs,
                100 * accuracy(p, sp.y_test), static_cast<long long>((p.array() == -1).count()));
  }
}

TEST(LearnTiming, DISABLED_SvmAndAnnOnPca30) {
  svm_and_ann(true);
  svm_and_ann(false);
}

TEST(LearnTiming, DISABLED_ForwardSelectionOf10WithLsmOn1170) {
  Eigen::MatrixXd X;
  Eigen::VectorXi y;
  synthetic(kNumFeatures, X, y, 2);
  ClassifierOptions co;
  co.threads = 1;
  const Lsm lsm(co);
  for (const int folds : {3, 5}) {
    SelectionOptions o;
    o.target_size = 10;
    o.folds = folds;
    const auto r = select_features(X, y, kNumActivities, lsm, o);
    std::printf("[timing] SFS (LSM, %d-fold) 10 of %lld features on %lld rows: %.1f s, %lld evaluations, "
                "accuracy %.2f %%\n",
                folds, static_cast<long long>(X.cols()), static_cast<long long>(X.rows()), r.seconds,
                r.evaluations, 100 * r.accuracy);
  }
}

}  // namespace
}  // namespace isense::har
