// Re-spacing of the snake's points, thesis §2.3.1: neighbours kept 2–4 units apart.
#include <cmath>
#include <vector>

#include "isense/mapfit/snake.hpp"

namespace isense::mapfit {
namespace {

double gap(const Eigen::MatrixX2d& p, Eigen::Index i, Eigen::Index j) {
  const double dx = p(i, 0) - p(j, 0), dy = p(i, 1) - p(j, 1);
  return std::sqrt(dx * dx + dy * dy);
}

/// Keeps the first point, then each point at least min_spacing from the last kept one;
/// finally drops kept points too close to the first (the closing gap). In place.
bool delete_close(Eigen::MatrixX2d& p, double min_spacing) {
  const Eigen::Index n = p.rows();
  if (n < 2) return false;
  Eigen::Index kept = 1;  // p.row(0 .. kept) are the kept points, compacted
  for (Eigen::Index i = 1; i < n; ++i)
    if (gap(p, i, kept - 1) >= min_spacing) {
      p(kept, 0) = p(i, 0);
      p(kept, 1) = p(i, 1);
      ++kept;
    }
  while (kept > 1 && gap(p, kept - 1, 0) < min_spacing) --kept;
  if (kept == n) return false;
  p.conservativeResize(kept, 2);
  return true;
}

/// Splits every gap g > max_spacing into k = ⌈g / max_spacing⌉ ≥ 2 equal parts, each
/// g/k ≤ max_spacing and > max_spacing·(k−1)/k ≥ max_spacing/2 ≥ min_spacing when max ≥ 2·min.
bool insert_far(Eigen::MatrixX2d& p, double max_spacing) {
  const Eigen::Index n = p.rows();
  if (n < 2) return false;
  Eigen::Index extra = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double g = gap(p, i, (i + 1) % n);
    if (g > max_spacing) extra += static_cast<Eigen::Index>(std::ceil(g / max_spacing)) - 1;
  }
  if (extra == 0) return false;
  Eigen::MatrixX2d out(n + extra, 2);
  Eigen::Index at = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index j = (i + 1) % n;
    out(at, 0) = p(i, 0);
    out(at, 1) = p(i, 1);
    ++at;
    const double g = gap(p, i, j);
    if (g <= max_spacing) continue;
    const auto parts = static_cast<int>(std::ceil(g / max_spacing));
    for (int k = 1; k < parts; ++k) {
      const double t = static_cast<double>(k) / parts;
      out(at, 0) = p(i, 0) + (p(j, 0) - p(i, 0)) * t;
      out(at, 1) = p(i, 1) + (p(j, 1) - p(i, 1)) * t;
      ++at;
    }
  }
  p = std::move(out);
  return true;
}

}  // namespace

bool respace_closed_curve(Eigen::MatrixX2d& points, double min_spacing, double max_spacing) {
  bool changed = false;
  // One deletion pass then one insertion pass suffices when max ≥ 2·min; the loop is a
  // guard for callers with a tighter band (it stops when a pass changes nothing).
  for (int pass = 0; pass < 8; ++pass) {
    const bool d = delete_close(points, min_spacing);
    const bool i = insert_far(points, max_spacing);
    if (!d && !i) break;
    changed = true;
  }
  return changed;
}

}  // namespace isense::mapfit
