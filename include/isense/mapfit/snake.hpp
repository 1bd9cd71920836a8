#pragma once
/// Point-based active snake contour on the Euclidean distance map of a point set, thesis
/// §2.2.2 (Eqs. 2.3–2.11) with the set-up of §2.3.1: a circle evolved for 250 semi-implicit
/// steps, re-spaced to keep neighbours 2–4 px apart, and the iterate of least E(S(n), M)
/// of Eq. (2.17) kept.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "isense/core/grid.hpp"
#include "isense/core/point_set.hpp"

namespace isense::mapfit {

struct SnakeOptions {
  double alpha = 4.20;  ///< elasticity α, Eq. (2.4); Table 2.2 (i), uniform sampling
  double beta = 0.60;   ///< rigidity β, Eq. (2.4); Table 2.2 (i)
  double gamma = 0.60;  ///< Euler step γ, Eqs. (2.10)–(2.11); Table 2.2 (i)
  double kappa = 1.80;  ///< external-force weight κ, Eqs. (2.10)–(2.11); Table 2.2 (i)
  int iterations = 250;        ///< evolution steps; §2.3.1 and Table 2.3
  double min_spacing = 2.0;    ///< min neighbour gap, grid cells (pixels); §2.3.1
  double max_spacing = 4.0;    ///< max neighbour gap, grid cells (pixels); §2.3.1
  bool keep_best = true;       ///< return the iterate of least E(S(n), M), Eq. (2.17); §2.3.1
  /// Stop as soon as E(S(n), M) (map units) falls below this; §2.3.1 ("error threshold").
  std::optional<double> error_threshold;
  /// Evaluate E(S(n), M) at n = 0, every error_every-th iteration and the last one (1 =
  /// every iteration, §2.3.1). E costs more than a step (two nearest-neighbour passes);
  /// keep_best and error_threshold see only the evaluated iterates. Not a change of the
  /// evolution, only of which iterate can be returned.
  int error_every = 1;
  /// Stop (SnakeTermination::kDiverged) when re-spacing makes more points than this
  /// multiple of the initial count: with γ small against κ the explicit force step κ/γ
  /// overshoots, the curve crumples and re-spacing splits every gap (×3 per step). A
  /// curve around a room has fewer points than the enclosing circle it starts from, so 4×
  /// is already a crumpled one. The best iterate so far is still returned. 0 = no limit.
  double max_point_growth = 4.0;
  /// Reproduce scikit-image 0.19 active_contour (periodic): fixed point count, no
  /// re-spacing, quadratic-spline force, tanh move cap, its convergence test. The
  /// potential is the same distance map U (image = −κU, w_line = 1, w_edge = 0).
  bool skimage_compatible = false;
  double max_px_move = 1.0;      ///< skimage's cap on a step, pixels (skimage mode only)
  double convergence_px = 0.1;   ///< skimage's `convergence`, pixels (skimage mode only)

  /// Throws core::OptionError naming the field: α, β ≥ 0, γ, κ > 0 (finite), iterations ≥ 0,
  /// 0 < min_spacing, 2·min_spacing ≤ max_spacing (so one split of a long gap never
  /// makes a short one), error_threshold finite ≥ 0, error_every ≥ 1, max_point_growth ≥ 0, max_px_move > 0,
  /// convergence_px ≥ 0.
  void Validate() const;
};

/// The initial curve: a circle (world units) or a polygon. Unset fields take defaults.
struct SnakeInit {
  /// Circle centre; default the centre of the map points' bounding box.
  std::optional<Eigen::Vector2d> centre;
  /// Circle radius; default the largest distance of a map point from the centre
  /// × (1 + radius_margin) + radius_margin_px grid cells.
  std::optional<double> radius;
  double radius_margin = 0.10;    ///< relative margin of the default radius
  double radius_margin_px = 5.0;  ///< absolute margin of the default radius, grid cells
  /// A closed polygon (rows in order, world units) instead of the circle.
  std::optional<core::PointSet> polygon;
  /// Points on the initial circle; default perimeter / ((min+max spacing)/2) px.
  std::optional<int> point_count;
  /// The thesis's "outside" initialisation: throw unless the circle encloses every map point.
  bool require_enclosing = false;
};

/// Where the potential U lives. Default: the grid covering the map points and the initial
/// curve with the longer side `long_side_cells` cells (Table 2.3's 525×525 map).
struct SnakeGrid {
  std::optional<core::GridGeometry> geometry;  ///< explicit grid (all map points inside)
  std::size_t long_side_cells = 525;           ///< Table 2.3 map size
  std::size_t padding_cells = 4;               ///< free cells around the initial curve
};

enum class SnakeTermination {
  kIterationLimit,   ///< ran options.iterations steps
  kErrorThreshold,   ///< E fell below options.error_threshold
  kConverged,        ///< skimage mode: its convergence test passed
  kCollapsed,        ///< fewer than 3 points left after re-spacing
  kDiverged,         ///< the point count exceeded max_point_growth × the initial count
};
const char* to_string(SnakeTermination t);

struct SnakeResult {
  core::PointSet points;     ///< N×2 world coordinates, closed curve in order
  core::PointSet points_px;  ///< the same in continuous pixel coordinates (col, row)
  core::GridGeometry grid;   ///< the potential's grid (pixel frame ↔ world)
  int iterations = 0;        ///< steps run
  int best_iteration = 0;    ///< iteration of the returned curve (0 = initial curve)
  double error_px = 0.0;     ///< E(S, M) of the returned curve, pixels (Eq. 2.17)
  double error = 0.0;        ///< the same in map units (error_px × resolution)
  /// E(S(n), M) in pixels for n = 0 (initial curve) … iterations; NaN where not evaluated.
  std::vector<double> error_history_px;
  double seconds = 0.0;               ///< total wall time
  double seconds_distance_map = 0.0;  ///< rasterisation + EDT share of it
  SnakeTermination termination = SnakeTermination::kIterationLimit;
  bool converged = false;  ///< termination is kErrorThreshold or kConverged
};

/// Fits a snake to the 2-D map points (world units). Throws std::invalid_argument for
/// an empty or bad point set, bad options (core::OptionError naming the field), an
/// initial circle not enclosing the map when init.require_enclosing, or map points
/// outside an explicit grid. Non-convergence is reported, not thrown.
SnakeResult fit_snake(const core::PointSet& map_points, const SnakeOptions& options = {},
                      const SnakeInit& init = {}, const SnakeGrid& grid = {});

/// Re-spacing of §2.3.1 on a closed curve (rows in order, pixels): drops points closer
/// than min_spacing to the previously kept one, then splits gaps longer than max_spacing
/// evenly. With max ≥ 2·min every gap ends in [min, max] (unless the curve is shorter
/// than 2·min, leaving < 3 points). Returns true if anything changed.
bool respace_closed_curve(Eigen::MatrixX2d& points, double min_spacing, double max_spacing);

}  // namespace isense::mapfit
