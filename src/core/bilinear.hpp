#pragma once
// Cell lookup of bilinear sampling on a grid of cell centres (private to the library).
#include <algorithm>
#include <cstddef>

namespace isense::core::detail {

/// Lower cell index and fraction of a continuous coordinate clamped to [0, n − 1].
inline void locate(double t, std::size_t n, std::size_t& i0, double& frac) {
  if (n == 1) {
    i0 = 0;
    frac = 0.0;
    return;
  }
  t = std::clamp(t, 0.0, static_cast<double>(n - 1));
  i0 = std::min(static_cast<std::size_t>(t), n - 2);
  frac = t - static_cast<double>(i0);
}

}  // namespace isense::core::detail
