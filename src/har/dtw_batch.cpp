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

typedef double Lanes __attribute__((vector_size(kDtwLanes * sizeof(double))));
typedef long long LaneBits __attribute__((vector_size(kDtwLanes * sizeof(double))));
constexpr int kStackLength = 64;

using BatchFn = void (*)(const double*, const double* const*, int, int, const double*,
                         const double*, double*);

__attribute__((always_inline)) inline void batch_body(const double* a, const double* const* b,
                                                      int n, int w, const double* abandon,
                                                      const double* tail, double* out) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  alignas(64) Lanes small[3 * (kStackLength + 1)];
  std::unique_ptr<Lanes[]> large;
  Lanes* B = small;  // B[j] = the candidates' j-th elements
  if (n > kStackLength) {
    large.reset(new Lanes[3 * (std::size_t(n) + 1)]);
    B = large.get();
  }
  Lanes* prev = B + n;
  Lanes* cur = prev + n + 1;
  Lanes limit;
  for (int l = 0; l < kDtwLanes; ++l) limit[l] = abandon[l];
  for (int j = 0; j < n; ++j)
    for (int l = 0; l < kDtwLanes; ++l) B[j][l] = b[l][j];
  const LaneBits magnitude = LaneBits{} + std::numeric_limits<long long>::max();  // clears the sign
  const Lanes inf = Lanes{} + kInf;
  for (int j = 0; j <= n; ++j) cur[j] = inf;
  Lanes ai = Lanes{} + a[0];
  cur[1] = (Lanes)((LaneBits)(ai - B[0]) & magnitude);
  for (int j = 1; j <= w; ++j) cur[j + 1] = (Lanes)((LaneBits)(ai - B[j]) & magnitude) + cur[j];
  Lanes t0 = Lanes{};
  if (tail)
    for (int l = 0; l < kDtwLanes; ++l) t0[l] = tail[l];
  LaneBits dead = cur[1] + t0 > limit;
  for (int i = 1; i < n; ++i) {
    bool all_dead = true;
    for (int l = 0; l < kDtwLanes; ++l) all_dead = all_dead && dead[l];
    if (all_dead) break;
    std::swap(prev, cur);
    const int lo = std::max(0, i - w), hi = std::min(n - 1, i + w);
    cur[lo] = inf;
    if (hi + 2 <= n) cur[hi + 2] = inf;
    ai = Lanes{} + a[i];
    Lanes left = inf, row_min = inf;
    for (int j = lo; j <= hi; ++j) {
      const Lanes up = prev[j + 1] < prev[j] ? prev[j + 1] : prev[j];
      const Lanes m = left < up ? left : up;
      left = (Lanes)((LaneBits)(ai - B[j]) & magnitude) + m;
      cur[j + 1] = left;
      row_min = left < row_min ? left : row_min;
    }
    if (tail) {
      Lanes ti;
      for (int l = 0; l < kDtwLanes; ++l) ti[l] = tail[std::size_t(i) * kDtwLanes + std::size_t(l)];
      row_min += ti;
    }
    dead |= row_min > limit;
  }
  for (int l = 0; l < kDtwLanes; ++l) out[l] = dead[l] ? kInf : cur[n][l];
}

void batch_baseline(const double* a, const double* const* b, int n, int w, const double* ab,
                    const double* tail, double* out) {
  batch_body(a, b, n, w, ab, tail, out);
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2"))) void batch_avx2(const double* a, const double* const* b, int n,
                                                int w, const double* ab, const double* tail,
                                                double* out) {
  batch_body(a, b, n, w, ab, tail, out);
}
__attribute__((target("avx512f"))) void batch_avx512(const double* a, const double* const* b,
                                                     int n, int w, const double* ab,
                                                     const double* tail, double* out) {
  batch_body(a, b, n, w, ab, tail, out);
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
                      const double* abandon, const double* tail, double* out) {
  static const BatchFn fn = pick();
  fn(a, b, n, w, abandon, tail, out);
}

}  // namespace isense::har::detail
