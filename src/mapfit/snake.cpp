// Active snake contour on a distance map, thesis §2.2.2 (Eqs. 2.3–2.11) and §2.3.1.
#include "isense/mapfit/snake.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "isense/core/distance_transform.hpp"
#include "isense/core/error.hpp"
#include "isense/core/error_criterion.hpp"
#include "isense/core/raster.hpp"
#include "mapfit/cyclic_banded.hpp"
#include "mapfit/snake_error.hpp"
#include "mapfit/snake_potential.hpp"

namespace isense::mapfit {

using core::OptionError;

void SnakeOptions::Validate() const {
  auto finite_at_least = [](double v, double lo, const char* field, bool strict) {
    if (!std::isfinite(v) || (strict ? !(v > lo) : !(v >= lo)))
      throw OptionError(field, std::string("must be finite and ") + (strict ? "> " : ">= ") +
                                   std::to_string(lo));
  };
  finite_at_least(alpha, 0.0, "alpha", false);
  finite_at_least(beta, 0.0, "beta", false);
  finite_at_least(gamma, 0.0, "gamma", true);
  finite_at_least(kappa, 0.0, "kappa", true);
  if (iterations < 0) throw OptionError("iterations", "must be >= 0");
  finite_at_least(min_spacing, 0.0, "min_spacing", true);
  if (!std::isfinite(max_spacing) || !(max_spacing >= 2.0 * min_spacing))
    throw OptionError("max_spacing", "must be finite and >= 2 * min_spacing");
  if (error_threshold) finite_at_least(*error_threshold, 0.0, "error_threshold", false);
  if (error_every < 1) throw OptionError("error_every", "must be >= 1");
  finite_at_least(max_point_growth, 0.0, "max_point_growth", false);
  finite_at_least(max_px_move, 0.0, "max_px_move", true);
  finite_at_least(convergence_px, 0.0, "convergence_px", false);
}

const char* to_string(SnakeTermination t) {
  switch (t) {
    case SnakeTermination::kIterationLimit: return "iteration limit";
    case SnakeTermination::kErrorThreshold: return "error below threshold";
    case SnakeTermination::kConverged: return "converged (skimage test)";
    case SnakeTermination::kCollapsed: return "collapsed (< 3 points)";
    case SnakeTermination::kDiverged: return "diverged (point count exploded)";
  }
  return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Circle {
  Eigen::Vector2d centre;
  double radius;
};

/// The grid: explicit, or covering points and circle/polygon with long side ≈ long_side_cells.
/// Default circle radius r = 1.1·r0 + 5·res, so res follows in closed form from
/// 2r + 2·pad·res = (cells − 1)·res.
core::GridGeometry choose_grid(const core::PointSet& map, const SnakeInit& init, const SnakeGrid& g,
                               const Eigen::Vector2d& centre, double r0) {
  if (g.geometry) {
    g.geometry->Validate();
    return *g.geometry;
  }
  if (g.long_side_cells < 2 * g.padding_cells + 16)
    throw OptionError("SnakeGrid::long_side_cells", "must be >= 2 * padding_cells + 16");
  const double usable = static_cast<double>(g.long_side_cells - 1 - 2 * g.padding_cells);
  Eigen::MatrixX2d extra;  // world points the grid must also hold: the initial curve's box
  double res;
  if (init.polygon) {
    extra = init.polygon->leftCols(2);
  } else if (init.radius) {
    extra.resize(2, 2);
    extra << centre.x() - *init.radius, centre.y() - *init.radius,
             centre.x() + *init.radius, centre.y() + *init.radius;
  }
  if (extra.rows() == 0) {
    const double denom = usable - 2.0 * init.radius_margin_px;
    res = 2.0 * r0 * (1.0 + init.radius_margin) / std::max(denom, 1.0);
    if (!(res > 0)) res = 1.0;  // a single map point: any scale works
    extra.resize(2, 2);
    const double r = r0 * (1.0 + init.radius_margin) + init.radius_margin_px * res;
    extra << centre.x() - r, centre.y() - r, centre.x() + r, centre.y() + r;
  } else {
    const Eigen::RowVector2d lo = map.colwise().minCoeff().cwiseMin(extra.colwise().minCoeff());
    const Eigen::RowVector2d hi = map.colwise().maxCoeff().cwiseMax(extra.colwise().maxCoeff());
    res = (hi - lo).maxCoeff() / usable;
    if (!(res > 0)) res = 1.0;
  }
  core::PointSet all(map.rows() + extra.rows(), 2);
  all << map, extra;
  return core::grid_covering(all, res, static_cast<double>(g.padding_cells) * res);
}

Eigen::MatrixX2d to_px(const core::GridGeometry& g, const Eigen::MatrixX2d& world) {
  Eigen::MatrixX2d p(world.rows(), 2);
  for (Eigen::Index i = 0; i < world.rows(); ++i) p.row(i) << g.col_of_x(world(i, 0)), g.row_of_y(world(i, 1));
  return p;
}

core::PointSet to_world(const core::GridGeometry& g, const Eigen::MatrixX2d& px) {
  core::PointSet w(px.rows(), 2);
  for (Eigen::Index i = 0; i < px.rows(); ++i) w.row(i) << g.x_of_col(px(i, 0)), g.y_of_row(px(i, 1));
  return w;
}

Eigen::MatrixX2d initial_curve(const core::PointSet& map, const SnakeOptions& o, const SnakeInit& init,
                               const core::GridGeometry& g, const Circle& c) {
  if (init.polygon) {
    core::validate_point_set(*init.polygon, "SnakeInit::polygon");
    if (init.polygon->rows() < 3 || init.polygon->cols() != 2)
      throw OptionError("SnakeInit::polygon", "needs >= 3 rows of 2-D points");
    return to_px(g, init.polygon->leftCols(2));
  }
  if (init.require_enclosing) {
    const double worst = (map.rowwise() - c.centre.transpose()).rowwise().norm().maxCoeff();
    if (worst >= c.radius)
      throw OptionError("SnakeInit::radius", "circle does not enclose all map points (farthest at " +
                                                 std::to_string(worst) + ")");
  }
  const double r_px = c.radius / g.resolution;
  int n = 0;
  if (init.point_count) {
    if (*init.point_count < 3) throw OptionError("SnakeInit::point_count", "must be >= 3");
    n = *init.point_count;
  } else {
    n = std::max(5, static_cast<int>(std::lround(2.0 * std::numbers::pi * r_px /
                                                 (0.5 * (o.min_spacing + o.max_spacing)))));
  }
  Eigen::MatrixX2d p(n, 2);
  const double cx = g.col_of_x(c.centre.x()), cy = g.row_of_y(c.centre.y());
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    p.row(i) << cx + r_px * std::cos(t), cy + r_px * std::sin(t);
  }
  return p;
}

using detail::SnakeErrorCriterion;

struct Evolution {
  Eigen::MatrixX2d best, last;
  int iterations = 0, best_iteration = 0;
  double best_error = 0.0;
  std::vector<double> history;
  SnakeTermination termination = SnakeTermination::kIterationLimit;
};

/// Records E for iteration n (if due: n = 0, every error_every-th, the last); returns
/// true when the threshold stops the run.
bool record(Evolution& ev, const Eigen::MatrixX2d& p, const SnakeErrorCriterion& error, int n,
            const SnakeOptions& o, double resolution) {
  if (n != 0 && n != o.iterations && n % o.error_every != 0) {
    ev.history.push_back(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  const double e = error(p);
  ev.history.push_back(e);
  if (n == 0 || e < ev.best_error) {
    ev.best_error = e;
    ev.best_iteration = n;
    ev.best = p;
  }
  return o.error_threshold && e * resolution < *o.error_threshold;
}

/// Thesis mode: Eqs. (2.10)–(2.11) then re-spacing, §2.3.1.
Evolution evolve_thesis(Eigen::MatrixX2d p, const detail::SnakePotential& u, const SnakeErrorCriterion& error,
                        const SnakeOptions& o, double resolution) {
  Evolution ev;
  const double d = 2 * o.alpha + 6 * o.beta + o.gamma, e = -o.alpha - 4 * o.beta, f = o.beta;
  detail::CyclicPentadiagonal solver;
  Eigen::VectorXd rx, ry;
  const Eigen::Index n0 = p.rows();
  if (record(ev, p, error, 0, o, resolution)) ev.termination = SnakeTermination::kErrorThreshold;
  for (int n = 1; n <= o.iterations && ev.termination == SnakeTermination::kIterationLimit; ++n) {
    const auto m = static_cast<std::size_t>(p.rows());
    if (solver.size() != m) solver = detail::CyclicPentadiagonal(m, d, e, f);
    rx.resize(p.rows());
    ry.resize(p.rows());
    for (Eigen::Index i = 0; i < p.rows(); ++i) {
      const Eigen::Vector2d g = u.gradient(p(i, 0), p(i, 1));
      rx[i] = o.gamma * p(i, 0) - o.kappa * g.x();
      ry[i] = o.gamma * p(i, 1) - o.kappa * g.y();
    }
    solver.solve(rx, ry);
    p.col(0) = rx;
    p.col(1) = ry;
    respace_closed_curve(p, o.min_spacing, o.max_spacing);
    ev.iterations = n;
    if (p.rows() < 3) {
      ev.history.push_back(std::numeric_limits<double>::quiet_NaN());
      ev.termination = SnakeTermination::kCollapsed;
      break;
    }
    if (o.max_point_growth > 0 && static_cast<double>(p.rows()) > o.max_point_growth * static_cast<double>(n0)) {
      ev.history.push_back(std::numeric_limits<double>::quiet_NaN());
      ev.termination = SnakeTermination::kDiverged;
      break;
    }
    if (record(ev, p, error, n, o, resolution)) ev.termination = SnakeTermination::kErrorThreshold;
  }
  ev.last = std::move(p);
  return ev;
}

/// scikit-image 0.19 active_contour, boundary_condition="periodic", on image −κU.
Evolution evolve_skimage(Eigen::MatrixX2d p, const detail::SnakePotential& u, const SnakeErrorCriterion& error,
                         const SnakeOptions& o, double resolution) {
  Evolution ev;
  thread_local detail::QuadraticSpline2D spline;
  spline.assign(u.values().data(), u.rows(), u.cols(), -o.kappa);  // image = −κU: skimage's +∇image = −κ∇U
  const std::size_t m = static_cast<std::size_t>(p.rows());
  const detail::CyclicPentadiagonal solver(m, 2 * o.alpha + 6 * o.beta + o.gamma, -o.alpha - 4 * o.beta, o.beta);
  constexpr int kOrder = 10;  // skimage's convergence_order
  std::vector<Eigen::MatrixX2d> save(kOrder);
  Eigen::VectorXd xn(p.rows()), yn(p.rows());
  record(ev, p, error, 0, o, resolution);
  for (int i = 0; i < o.iterations; ++i) {
    for (Eigen::Index k = 0; k < p.rows(); ++k) {
      const Eigen::Vector2d g = spline.gradient(p(k, 0), p(k, 1));
      xn[k] = o.gamma * p(k, 0) + g.x();
      yn[k] = o.gamma * p(k, 1) + g.y();
    }
    solver.solve(xn);
    solver.solve(yn);
    for (Eigen::Index k = 0; k < p.rows(); ++k) {
      p(k, 0) += o.max_px_move * std::tanh(xn[k] - p(k, 0));
      p(k, 1) += o.max_px_move * std::tanh(yn[k] - p(k, 1));
    }
    ev.iterations = i + 1;
    const bool due = (i + 1) % o.error_every == 0 || i + 1 == o.iterations;
    ev.history.push_back(due ? error(p) : std::numeric_limits<double>::quiet_NaN());
    const int j = i % (kOrder + 1);
    if (j < kOrder) {
      save[static_cast<std::size_t>(j)] = p;
      continue;
    }
    double dist = std::numeric_limits<double>::infinity();
    for (const auto& s : save) dist = std::min(dist, (s - p).cwiseAbs().rowwise().sum().maxCoeff());
    if (dist < o.convergence_px) {
      ev.termination = SnakeTermination::kConverged;
      break;
    }
  }
  ev.best_iteration = ev.iterations;  // skimage returns its last iterate
  if (std::isnan(ev.history.back())) ev.history.back() = error(p);
  ev.best_error = ev.history.back();
  ev.best = ev.last = std::move(p);
  return ev;
}

}  // namespace

SnakeResult fit_snake(const core::PointSet& map_points, const SnakeOptions& options, const SnakeInit& init,
                      const SnakeGrid& grid) {
  const auto t0 = Clock::now();
  options.Validate();
  if (map_points.rows() == 0) throw std::invalid_argument("fit_snake: map_points is empty");
  core::validate_point_set(map_points, "fit_snake: map_points");
  if (map_points.cols() != 2) throw std::invalid_argument("fit_snake: map_points must be 2-D");
  if (!std::isfinite(init.radius_margin) || init.radius_margin < 0)
    throw OptionError("SnakeInit::radius_margin", "must be finite and >= 0");
  if (!std::isfinite(init.radius_margin_px) || init.radius_margin_px < 0)
    throw OptionError("SnakeInit::radius_margin_px", "must be finite and >= 0");
  if (init.centre && !init.centre->allFinite()) throw OptionError("SnakeInit::centre", "must be finite");
  if (init.radius && !(std::isfinite(*init.radius) && *init.radius > 0))
    throw OptionError("SnakeInit::radius", "must be finite and > 0");

  const Eigen::Vector2d centre = init.centre.value_or(
      (0.5 * (map_points.colwise().minCoeff() + map_points.colwise().maxCoeff())).transpose());
  const double r0 = (map_points.rowwise() - centre.transpose()).rowwise().norm().maxCoeff();
  SnakeResult out;
  out.grid = choose_grid(map_points, init, grid, centre, r0);
  const double res = out.grid.resolution;
  const Circle circle{centre, init.radius.value_or(r0 * (1 + init.radius_margin) + init.radius_margin_px * res)};
  const Eigen::MatrixX2d p0 = initial_curve(map_points, options, init, out.grid, circle);

  // Potential U, Eq. (2.7): EDT of the rasterized map points, in pixels.
  detail::SnakePotential& u = detail::SnakePotential::for_this_thread();
  u.build(map_points, out.grid);
  out.seconds_distance_map = seconds_since(t0);
  const SnakeErrorCriterion error(to_px(out.grid, map_points));

  Evolution ev;
  if (options.skimage_compatible) {
    ev = evolve_skimage(p0, u, error, options, res);
  } else {
    ev = evolve_thesis(p0, u, error, options, res);
  }
  const bool use_best = options.keep_best && !options.skimage_compatible;
  const Eigen::MatrixX2d& chosen = use_best ? ev.best : ev.last;
  out.points_px = chosen;
  out.points = to_world(out.grid, chosen);
  out.iterations = ev.iterations;
  out.best_iteration = use_best ? ev.best_iteration : ev.iterations;
  out.error_px = use_best ? ev.best_error
                          : (std::isnan(ev.history.back()) ? error(chosen) : ev.history.back());
  out.error = out.error_px * res;
  out.error_history_px = std::move(ev.history);
  out.termination = ev.termination;
  out.converged = ev.termination == SnakeTermination::kErrorThreshold ||
                  ev.termination == SnakeTermination::kConverged;
  out.seconds = seconds_since(t0);
  return out;
}

}  // namespace isense::mapfit
