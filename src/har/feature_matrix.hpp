#pragma once
// One feature matrix (segments × features, column-major) from a per-segment extractor,
// shared by the feature sets so that the blocked transpose lives in one place.

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "isense/core/parallel.hpp"

namespace isense::har::detail {

/// Calls `fill(i, row)` for every segment i < n with a buffer of `cols` doubles to fill, in
/// parallel blocks of consecutive segments, and returns the n × cols matrix. Each block is
/// transposed into the result column by column: 16 contiguous values per column instead of
/// `cols` scattered writes (one page each) per segment.
template <class Fill>
Eigen::MatrixXd feature_matrix(std::size_t n, int cols, unsigned threads, const Fill& fill) {
  Eigen::MatrixXd X(static_cast<Eigen::Index>(n), cols);
  constexpr std::size_t kBlock = 16;
  const auto width = static_cast<std::size_t>(cols);
  core::parallel_for((n + kBlock - 1) / kBlock, [&](std::size_t b) {
    thread_local std::vector<double> buffer;
    buffer.resize(kBlock * width);
    const std::size_t first = b * kBlock, count = std::min(n, first + kBlock) - first;
    for (std::size_t k = 0; k < count; ++k) fill(first + k, buffer.data() + k * width);
    for (std::size_t j = 0; j < width; ++j) {
      double* column = X.col(static_cast<Eigen::Index>(j)).data() + first;
      for (std::size_t k = 0; k < count; ++k) column[k] = buffer[k * width + j];
    }
  }, threads);
  return X;
}

}  // namespace isense::har::detail
