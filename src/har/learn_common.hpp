#pragma once
/// Private helpers shared by the learning code (svm, ann, pca, feature selection).
#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "isense/core/parallel.hpp"

namespace isense::har::detail {

/// Throws std::invalid_argument unless X is N × D with N ≥ 1, D ≥ 1, all finite, y has N
/// labels in [0, num_classes) and num_classes ≥ 1. `who` prefixes the message.
void check_training_set(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes,
                        const std::string& who);

/// Throws std::invalid_argument unless X has `num_features` columns and finite entries.
void check_query(const Eigen::MatrixXd& X, int num_features, const std::string& who);

/// Number of distinct labels present in y.
int distinct_labels(const Eigen::VectorXi& y, int num_classes);

/// body(begin, end) over [0, n) in blocks of `block` rows on parallel_for workers.
template <class Body>
void for_row_blocks(Eigen::Index n, unsigned threads, Body&& body, Eigen::Index block = 64) {
  if (n <= 0) return;
  const auto blocks = static_cast<std::size_t>((n + block - 1) / block);
  core::parallel_for(
      blocks,
      [&](std::size_t b) {
        const Eigen::Index begin = static_cast<Eigen::Index>(b) * block;
        body(begin, std::min(n, begin + block));
      },
      threads);
}

/// Platform-independent random numbers: std::mt19937_64's sequence is fixed by the
/// standard, the distributions of <random> are not, so we draw from it ourselves.
class Rng {
 public:
  explicit Rng(unsigned long long seed) : engine_(seed) {}
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform integer in [0, n), n ≥ 1, without modulo bias.
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
    std::uint64_t r;
    do r = engine_();
    while (r >= limit);
    return r % n;
  }
  /// Fisher–Yates.
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[below(i)]);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace isense::har::detail
