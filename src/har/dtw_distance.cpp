#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "har/dtw_kernel.hpp"
#include "isense/har/dtw.hpp"

namespace isense::har {
namespace detail {

// Rolling rows with a +∞ sentinel at index 0: prev[j + 1] = D(i−1, j), cur[j + 1] = D(i, j).
// Cells outside the band are +∞, so each cell is fl(cost + min of the three neighbours),
// exactly the naive recursion. Row minima never decrease (every cell adds a cost ≥ 0 to a
// cell of the previous row or to its left neighbour), so abandoning on them is exact.
double dtw_kernel(const double* a, const double* b, int n, int w, double abandon, double* buf) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double* prev = buf;
  double* cur = buf + n + 1;
  std::fill(cur, cur + n + 1, inf);
  cur[1] = std::abs(a[0] - b[0]);
  for (int j = 1; j <= w; ++j) cur[j + 1] = std::abs(a[0] - b[j]) + cur[j];
  if (cur[1] > abandon) return inf;
  for (int i = 1; i < n; ++i) {
    std::swap(prev, cur);
    const int lo = std::max(0, i - w), hi = std::min(n - 1, i + w);
    cur[lo] = inf;  // left of the band (or the sentinel)
    if (hi + 2 <= n) cur[hi + 2] = inf;  // right of the band, read by the next row
    const double ai = a[i];
    double left = inf, row_min = inf;
    for (int j = lo; j <= hi; ++j) {
      const double up = std::min(prev[j], prev[j + 1]);
      left = std::abs(ai - b[j]) + std::min(up, left);
      cur[j + 1] = left;
      row_min = std::min(row_min, left);
    }
    if (row_min > abandon) return inf;
  }
  return cur[n];
}

double lb_kim(const double* a, const double* b, int n, int w) {
  if (n == 1) return std::abs(a[0] - b[0]);
  double lb = std::abs(a[0] - b[0]) + std::abs(a[n - 1] - b[n - 1]);
  if (n >= 4) {  // the second and second-to-last cells are then distinct from the rest
    const double diag = std::abs(a[1] - b[1]);
    const double diag_end = std::abs(a[n - 2] - b[n - 2]);
    if (w == 0) return lb + diag + diag_end;
    lb += std::min({std::abs(a[0] - b[1]), std::abs(a[1] - b[0]), diag});
    lb += std::min({std::abs(a[n - 1] - b[n - 2]), std::abs(a[n - 2] - b[n - 1]), diag_end});
  }
  return lb;
}

namespace {

/// out[i] = the best (by `first`) of s[i−w..i+w]: monotone queue of candidate indices, O(n).
template <class First>
void sliding_extreme(const double* s, int n, int w, double* out, First first) {
  std::vector<int> queue(static_cast<std::size_t>(n));
  int head = 0, tail = 0, next = 0;
  for (int i = 0; i < n; ++i) {
    for (const int hi = std::min(n - 1, i + w); next <= hi; ++next) {
      while (tail > head && !first(s[queue[std::size_t(tail - 1)]], s[next])) --tail;
      queue[std::size_t(tail++)] = next;
    }
    while (queue[std::size_t(head)] < i - w) ++head;
    out[i] = s[queue[std::size_t(head)]];
  }
}

}  // namespace

void dtw_envelope(const double* s, int n, int w, double* upper, double* lower) {
  sliding_extreme(s, n, w, upper, [](double kept, double x) { return kept > x; });
  sliding_extreme(s, n, w, lower, [](double kept, double x) { return kept < x; });
}

double lb_keogh(const double* q, const double* upper, const double* lower, int n) {
  double lb = 0.0;
  for (int i = 0; i < n; ++i) lb += std::max({q[i] - upper[i], lower[i] - q[i], 0.0});
  return lb;
}

}  // namespace detail

double dtw_distance(const double* a, const double* b, int n, int window, double abandon_above) {
  if (n < 1) throw std::invalid_argument("dtw_distance: n must be ≥ 1, got " + std::to_string(n));
  if (!a || !b) throw std::invalid_argument("dtw_distance: null sequence");
  constexpr int kStackLength = 256;
  const int w = detail::dtw_band(n, window);
  if (n <= kStackLength) {
    double buf[2 * (kStackLength + 1)];
    return detail::dtw_kernel(a, b, n, w, abandon_above, buf);
  }
  std::vector<double> buf(2 * (static_cast<std::size_t>(n) + 1));
  return detail::dtw_kernel(a, b, n, w, abandon_above, buf.data());
}

}  // namespace isense::har
