#include "isense/core/distance_transform.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "isense/core/error.hpp"
#include "isense/core/parallel.hpp"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace isense::core {
namespace {

// Column distance of a column without features. Larger than any real one (rows < 2^30)
// and small enough that g + 1 cannot overflow.
constexpr std::int32_t kInf = std::int32_t{1} << 30;
// Columns per task in the column pass: wide enough for contiguous vector loads.
constexpr std::size_t kColumnBlock = 256;

/// Asks the kernel to back the 2 MiB-aligned interior of [p, p + bytes) with huge pages.
/// Large buffers are fresh mmap()s on every call, and first-touch faults on 4 KiB pages
/// cost more than the transform itself (measured: 250 ms vs 23 ms for the 80 MB of a
/// 2048² transform on the reference VM). Only a hint: contents are unaffected and a
/// failure or a non-Linux system just means ordinary pages.
void advise_huge_pages([[maybe_unused]] void* p, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

/// n copies of fill in a buffer reserved (untouched) and advised before it is written.
template <typename T>
std::vector<T> cells(std::size_t n, T fill) {
  std::vector<T> v;
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(T));
  v.resize(n, fill);
  return v;
}

template <typename T>
Grid<T> grid_of(const GridGeometry& geometry, T fill) {
  Grid<T> grid;
  grid.geometry = geometry;
  grid.values = cells(geometry.cell_count(), fill);
  return grid;
}

/// Runs body(begin, end) over [0, n) in `tasks` contiguous chunks on `threads` workers.
template <typename Body>
void for_chunks(std::size_t n, std::size_t chunk, unsigned threads, const Body& body) {
  const std::size_t tasks = (n + chunk - 1) / chunk;
  if (threads == 1 || tasks <= 1) {
    body(std::size_t{0}, n);
    return;
  }
  parallel_for(
      tasks, [&](std::size_t t) { body(t * chunk, std::min(n, (t + 1) * chunk)); }, threads);
}

/// Pass 1, columns [c0, c1): g(r,c) = |r − nearest feature row in column c| (kInf if
/// none). Sweeps whole rows so every inner loop runs over contiguous memory.
void column_pass(const std::uint8_t* f, std::int32_t* g, std::size_t rows, std::size_t cols,
                 std::size_t c0, std::size_t c1) {
  for (std::size_t c = c0; c < c1; ++c) g[c] = f[c] ? 0 : kInf;
  for (std::size_t r = 1; r < rows; ++r) {
    const std::uint8_t* fr = f + r * cols;
    const std::int32_t* up = g + (r - 1) * cols;
    std::int32_t* gr = g + r * cols;
    for (std::size_t c = c0; c < c1; ++c) gr[c] = fr[c] ? 0 : std::min(up[c] + 1, kInf);
  }
  for (std::size_t r = rows - 1; r-- > 0;) {
    const std::int32_t* down = g + (r + 1) * cols;
    std::int32_t* gr = g + r * cols;
    for (std::size_t c = c0; c < c1; ++c) gr[c] = std::min(gr[c], down[c] + 1);
  }
}

/// Pass 1 when nearest features are wanted: near(r,c) = row of the nearest feature in
/// column c (−1 if none), and g as above.
void column_pass_nearest(const std::uint8_t* f, std::int32_t* g, std::int32_t* near,
                         std::size_t rows, std::size_t cols, std::size_t c0, std::size_t c1) {
  for (std::size_t c = c0; c < c1; ++c) near[c] = f[c] ? 0 : -1;
  for (std::size_t r = 1; r < rows; ++r) {
    const auto ri = static_cast<std::int32_t>(r);
    for (std::size_t c = c0; c < c1; ++c)
      near[r * cols + c] = f[r * cols + c] ? ri : near[(r - 1) * cols + c];
  }
  for (std::size_t r = rows; r-- > 0;) {
    const auto ri = static_cast<std::int32_t>(r);
    for (std::size_t c = c0; c < c1; ++c) {
      std::int32_t& cur = near[r * cols + c];
      if (r + 1 < rows) {
        const std::int32_t below = near[(r + 1) * cols + c];
        if (below > ri && (cur < 0 || below - ri < ri - cur)) cur = below;
      }
      g[r * cols + c] = cur < 0 ? kInf : std::abs(ri - cur);
    }
  }
}

/// Per-worker scratch for the row pass: the stack of parabola sites s, the start t of
/// each one's interval and its height h = g(s)².
struct RowScratch {
  explicit RowScratch(std::size_t n) : s(n), t(n), h(n) {}
  std::vector<std::int32_t> s, t;
  std::vector<std::int64_t> h;
};

/// Pass 2 on one row (Meijster, Roerdink & Hesselink 2000): the lower envelope of the
/// parabolas (x − u)² + g(u)², evaluated at every x. Writes out[x] and, if site is not
/// null, the column of the minimising parabola. The row must hold a finite g.
void row_pass(const std::int32_t* g, std::int64_t n, RowScratch& w, std::int64_t* out,
              std::int32_t* site) {
  std::int32_t* s = w.s.data();
  std::int32_t* t = w.t.data();
  std::int64_t* h = w.h.data();
  std::int64_t q = -1;
  for (std::int64_t u = 0; u < n; ++u) {
    if (g[u] >= kInf) continue;
    const std::int64_t hu = std::int64_t{g[u]} * g[u];
    // Pop the sites that u beats at the start of their interval.
    while (q >= 0) {
      const std::int64_t a = t[q] - s[q], b = t[q] - u;
      if (a * a + h[q] <= b * b + hu) break;
      --q;
    }
    if (q < 0) {
      q = 0;
      s[0] = static_cast<std::int32_t>(u);
      t[0] = 0;
      h[0] = hu;
      continue;
    }
    // First x where u is strictly better: 1 + floor((u² − i² + hu − hi) / (2(u − i))).
    const std::int64_t i = s[q];
    const std::int64_t num = u * u - i * i + hu - h[q], den = 2 * (u - i);
    std::int64_t sep = num / den;
    if (num % den != 0 && num < 0) --sep;
    if (sep + 1 < n) {
      ++q;
      s[q] = static_cast<std::int32_t>(u);
      t[q] = static_cast<std::int32_t>(sep + 1);
      h[q] = hu;
    }
  }
  for (std::int64_t x = n - 1; x >= 0; --x) {
    const std::int64_t d = x - s[q];
    out[x] = d * d + h[q];
    if (site) site[x] = s[q];
    if (x == t[q]) --q;
  }
}

void fill_empty(DistanceTransformResult& result, bool nearest) {
  const GridGeometry& g = result.squared_distance.geometry;
  const auto sentinel = static_cast<std::int64_t>(g.rows * g.rows + g.cols * g.cols);
  std::fill(result.squared_distance.values.begin(), result.squared_distance.values.end(),
            sentinel);
  std::fill(result.distance.values.begin(), result.distance.values.end(),
            std::sqrt(static_cast<double>(sentinel)));
  if (nearest) result.nearest = grid_of<std::int64_t>(g, -1);
}

std::size_t count_features(const std::vector<std::uint8_t>& values) {
  std::size_t n = 0;
  for (const std::uint8_t v : values) n += v != 0;
  return n;
}

}  // namespace

void DistanceTransformOptions::Validate() const {
  if (threads > 1024) throw OptionError("threads", "must be <= 1024");
}

DistanceTransformResult distance_transform(const BinaryGrid& features,
                                           const DistanceTransformOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  validate_grid(features, "distance_transform");
  options.Validate();
  const unsigned threads = options.threads == 0 ? default_threads() : options.threads;
  const GridGeometry& geo = features.geometry;
  const std::size_t rows = geo.rows, cols = geo.cols;

  DistanceTransformResult result;
  result.feature_count = count_features(features.values);
  result.has_features = result.feature_count > 0;
  result.squared_distance = grid_of<std::int64_t>(geo, 0);
  result.distance = grid_of<double>(geo, 0.0);
  if (!result.has_features) {
    fill_empty(result, options.nearest);
  } else {
    std::vector<std::int32_t> g = cells<std::int32_t>(rows * cols, 0), near;
    if (options.nearest) near = cells<std::int32_t>(rows * cols, 0);
    const std::uint8_t* f = features.values.data();
    for_chunks(cols, kColumnBlock, threads, [&](std::size_t c0, std::size_t c1) {
      if (options.nearest)
        column_pass_nearest(f, g.data(), near.data(), rows, cols, c0, c1);
      else
        column_pass(f, g.data(), rows, cols, c0, c1);
    });
    if (options.nearest) result.nearest = grid_of<std::int64_t>(geo, 0);
    const std::size_t row_chunk = std::max<std::size_t>(1, rows / (8 * threads));
    for_chunks(rows, row_chunk, threads, [&](std::size_t r0, std::size_t r1) {
      RowScratch scratch(cols);
      std::vector<std::int32_t> site(options.nearest ? cols : 0);
      for (std::size_t r = r0; r < r1; ++r) {
        std::int64_t* sq = result.squared_distance.row_data(r);
        row_pass(g.data() + r * cols, static_cast<std::int64_t>(cols), scratch, sq,
                 options.nearest ? site.data() : nullptr);
        double* d = result.distance.row_data(r);
        for (std::size_t c = 0; c < cols; ++c) d[c] = std::sqrt(static_cast<double>(sq[c]));
        if (options.nearest) {
          std::int64_t* nr = result.nearest.row_data(r);
          for (std::size_t c = 0; c < cols; ++c)
            nr[c] = std::int64_t{near[r * cols + site[c]]} * static_cast<std::int64_t>(cols) +
                    site[c];
        }
      }
    });
  }
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace isense::core
