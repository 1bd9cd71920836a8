// DTW of one query against kDtwLanes candidates at once: the scalar recursion of
// dtw_kernel with every operation applied lane-wise (GCC vector extensions), so each lane
// is bit-identical to dtw_kernel. Compiled three times (baseline, AVX2, AVX-512F) and
// chosen at run time; only add, subtract, min and a sign mask are used, so all three give
// the same bits.
#include <algorithm>
#include <limits>
#include <memory>

#include "har/dtw_kernel.hpp"

namespace isense::har::detail {
namespace {

typedef double Lanes __attribute__((vector_size(kDtwLanes / 2 * sizeof(double))));
typedef long long LaneBits __attribute__((vector_size(kDtwLanes / 2 * sizeof(double))));
constexpr int kStackLength = 64;

using BatchFn = void (*)(const double*, const double* const*, int, int, const double*, double*);

constexpr int kWidth = kDtwLanes / 2;  ///< lanes per vector; two vectors = two chains

// Two independent 8-lane chains per cell hide the add/min latency of the left-neighbour
// dependency.
__attribute__((always_inline)) inline void batch_body(const double* a, const double* const* b,
                                                      int n, int w, const double* abandon,
                                                      double* out) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::size_t rows = std::size_t(n) + 1;
  alignas(64) Lanes small[6 * (kStackLength + 1)];
  std::unique_ptr<Lanes[]> large;
  Lanes* B = small;  // B[2j + h] = chain h's j-th elements
  if (n > kStackLength) {
    large.reset(new Lanes[6 * rows]);
    B = large.get();
  }
  Lanes* prev = B + 2 * rows;  // prev[2(j+1) + h] = D(i−1, j) of chain h
  Lanes* cur = prev + 2 * rows;
  Lanes limit[2];
  for (int l = 0; l < kDtwLanes; ++l) limit[l / kWidth][l % kWidth] = abandon[l];
  for (int j = 0; j < n; ++j)
    for (int l = 0; l < kDtwLanes; ++l) B[2 * j + l / kWidth][l % kWidth] = b[l][j];
  const LaneBits magnitude = LaneBits{} + std::numeric_limits<long long>::max();  // clears the sign
  const Lanes inf = Lanes{} + kInf;
  for (std::size_t j = 0; j < 2 * rows; ++j) cur[j] = inf;
  Lanes ai = Lanes{} + a[0];
  for (int h = 0; h < 2; ++h) {
    cur[2 + h] = (Lanes)((LaneBits)(ai - B[h]) & magnitude);
    for (int j = 1; j <= w; ++j)
      cur[2 * (j + 1) + h] = (Lanes)((LaneBits)(ai - B[2 * j + h]) & magnitude) + cur[2 * j + h];
  }
  LaneBits dead0 = cur[2] > limit[0], dead1 = cur[3] > limit[1];
  for (int i = 1; i < n; ++i) {
    bool all_dead = true;
    for (int l = 0; l < kWidth; ++l) all_dead = all_dead && dead0[l] && dead1[l];
    if (all_dead) break;
    std::swap(prev, cur);
    const int lo = std::max(0, i - w), hi = std::min(n - 1, i + w);
    cur[2 * lo] = cur[2 * lo + 1] = inf;
    if (hi + 2 <= n) cur[2 * (hi + 2)] = cur[2 * (hi + 2) + 1] = inf;
    ai = Lanes{} + a[i];
    Lanes left0 = inf, left1 = inf, min0 = inf, min1 = inf;
    for (int j = lo; j <= hi; ++j) {
      const Lanes* p = prev + 2 * j;  // p[0..1] = D(i−1, j−1), p[2..3] = D(i−1, j)
      const Lanes up0 = p[2] < p[0] ? p[2] : p[0];
      const Lanes up1 = p[3] < p[1] ? p[3] : p[1];
      const Lanes m0 = left0 < up0 ? left0 : up0;
      const Lanes m1 = left1 < up1 ? left1 : up1;
      left0 = (Lanes)((LaneBits)(ai - B[2 * j]) & magnitude) + m0;
      left1 = (Lanes)((LaneBits)(ai - B[2 * j + 1]) & magnitude) + m1;
      cur[2 * (j + 1)] = left0;
      cur[2 * (j + 1) + 1] = left1;
      min0 = left0 < min0 ? left0 : min0;
      min1 = left1 < min1 ? left1 : min1;
    }
    dead0 |= min0 > limit[0];
    dead1 |= min1 > limit[1];
  }
  for (int l = 0; l < kWidth; ++l) {
    out[l] = dead0[l] ? kInf : cur[2 * n][l];
    out[kWidth + l] = dead1[l] ? kInf : cur[2 * n + 1][l];
  }
}

void batch_baseline(const double* a, const double* const* b, int n, int w, const double* ab,
                    double* out) {
  batch_body(a, b, n, w, ab, out);
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2"))) void batch_avx2(const double* a, const double* const* b, int n,
                                                int w, const double* ab, double* out) {
  batch_body(a, b, n, w, ab, out);
}
__attribute__((target("avx512f"))) void batch_avx512(const double* a, const double* const* b,
                                                     int n, int w, const double* ab, double* out) {
  batch_body(a, b, n, w, ab, out);
}
#endif

BatchFn pick() {
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return batch_avx512;
  if (__builtin_cpu_supports("avx2")) return batch_avx2;
#endif
  return batch_baseline;
}

}  // namespace

void dtw_kernel_batch(const double* a, const double* const* b, int n, int w,
                      const double* abandon, double* out) {
  static const BatchFn fn = pick();
  fn(a, b, n, w, abandon, out);
}

bool dtw_kernel_batch_variant(int variant, const double* a, const double* const* b, int n,
                              int w, const double* abandon, double* out) {
  BatchFn fn = variant == 0 ? batch_baseline : nullptr;
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  if (variant == 1 && __builtin_cpu_supports("avx2")) fn = batch_avx2;
  if (variant == 2 && __builtin_cpu_supports("avx512f")) fn = batch_avx512;
#endif
  if (!fn) return false;
  fn(a, b, n, w, abandon, out);
  return true;
}

}  // namespace isense::har::detail
