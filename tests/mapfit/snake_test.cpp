#include "isense/mapfit/snake.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "isense/core/error.hpp"
#include "isense/core/distance_transform.hpp"
#include "isense/core/error_criterion.hpp"
#include "isense/core/raster.hpp"
#include "mapfit/cyclic_banded.hpp"
#include "mapfit/snake_error.hpp"
#include "mapfit/snake_potential.hpp"

namespace isense::mapfit {
namespace {

constexpr double kSolveTol = 1e-10;        // banded vs dense solve, relative to ‖x‖∞
constexpr double kCircleRadialTol = 0.5;   // px, mean radial error (brief)
constexpr double kSquareSideTol = 2.0;     // px, away from corners (brief)

core::PointSet circle_points(double cx, double cy, double r, int n) {
  core::PointSet p(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    p.row(i) << cx + r * std::cos(t), cy + r * std::sin(t);
  }
  return p;
}

core::PointSet square_points(double half, double step) {
  const int per_side = static_cast<int>(std::lround(2 * half / step));
  core::PointSet p(4 * per_side, 2);
  int k = 0;
  for (int i = 0; i < per_side; ++i) {
    const double s = -half + step * i;
    p.row(k++) << s, -half;
    p.row(k++) << half, s;
    p.row(k++) << -s, half;
    p.row(k++) << -half, -s;
  }
  return p;
}

// ---- cyclic penta-diagonal solver: fast versus dense ------------------------------
class CyclicSolveTest : public ::testing::TestWithParam<int> {};

TEST_P(CyclicSolveTest, EqualsDenseSolve) {
  const auto n = static_cast<std::size_t>(GetParam());
  std::mt19937 rng(42 + GetParam());
  std::uniform_real_distribution<double> u(0.0, 5.0), v(-100.0, 100.0);
  for (int trial = 0; trial < 5; ++trial) {
    const double alpha = u(rng), beta = u(rng), gamma = 0.01 + u(rng);
    const double d = 2 * alpha + 6 * beta + gamma, e = -alpha - 4 * beta, f = beta;
    const Eigen::MatrixXd a = detail::dense_cyclic_pentadiagonal(n, d, e, f);
    Eigen::VectorXd rhs(static_cast<Eigen::Index>(n));
    for (auto& x : rhs) x = v(rng);
    const Eigen::VectorXd expected = a.partialPivLu().solve(rhs);
    Eigen::VectorXd got = rhs;
    detail::CyclicPentadiagonal(n, d, e, f).solve(got);
    EXPECT_LE((got - expected).lpNorm<Eigen::Infinity>(), kSolveTol * (1 + expected.lpNorm<Eigen::Infinity>()))
        << "n=" << n << " alpha=" << alpha << " beta=" << beta << " gamma=" << gamma;
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, CyclicSolveTest, ::testing::Values(3, 4, 5, 6, 7, 8, 13, 500));

TEST(CyclicSolve, ThesisParametersAtThesisSize) {
  const SnakeOptions o;
  const std::size_t n = 450;
  const double d = 2 * o.alpha + 6 * o.beta + o.gamma, e = -o.alpha - 4 * o.beta, f = o.beta;
  Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(n), -3, 7).array().sin();
  const Eigen::VectorXd expected = detail::dense_cyclic_pentadiagonal(n, d, e, f).ldlt().solve(rhs);
  detail::CyclicPentadiagonal(n, d, e, f).solve(rhs);
  EXPECT_LE((rhs - expected).lpNorm<Eigen::Infinity>(), kSolveTol);
}

TEST(CyclicSolve, TwoRightHandSidesEqualTwoSolves) {
  for (const std::size_t n : {3u, 4u, 5u, 6u, 451u}) {
    const double d = 2 * 4.2 + 6 * 0.6 + 0.6, e = -4.2 - 4 * 0.6, f = 0.6;
    const detail::CyclicPentadiagonal solver(n, d, e, f);
    Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(n), -3, 7).array().sin();
    Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(n), 5, -2).array().cos();
    Eigen::VectorXd x1 = x, y1 = y;
    solver.solve(x1);
    solver.solve(y1);
    solver.solve(x, y);
    EXPECT_LE((x - x1).lpNorm<Eigen::Infinity>(), 1e-12) << "n=" << n;
    EXPECT_LE((y - y1).lpNorm<Eigen::Infinity>(), 1e-12) << "n=" << n;
  }
}

// ---- the fit's potential and error: equal to the core reference implementations ----
TEST(SnakePotential, EqualsDistanceSamplerEverywhere) {
  // Points on and off cell centres, in the interior, on the border rows/columns and
  // outside the grid (clamped), against the general-purpose sampler.
  const core::PointSet map = square_points(20.0, 1.3);
  const core::GridGeometry g = core::grid_covering(map, 0.5, 3.0);
  auto& u = detail::SnakePotential::for_this_thread();
  u.build(map, g);
  const auto dt = core::distance_transform(core::rasterize(map, g).occupied);
  EXPECT_EQ(u.values(), dt.distance.values);
  core::Grid<double> pixels = dt.distance;
  pixels.geometry = core::GridGeometry::pixels(g.rows, g.cols);
  const core::DistanceSampler reference(std::move(pixels));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(-3.0, static_cast<double>(g.cols) + 2.0), y(-3.0, static_cast<double>(g.rows) + 2.0);
  for (int i = 0; i < 2000; ++i) {
    const double px = i < 8 ? (i % 2 ? 0.0 : static_cast<double>(g.cols - 1)) : x(rng);
    const double py = i < 8 ? (i / 2 % 2 ? 0.0 : static_cast<double>(g.rows - 1)) : y(rng);
    const core::FieldSample want = reference.sample(px, py);
    const Eigen::Vector2d got = u.gradient(px, py);
    EXPECT_EQ(got.x(), want.d_dx) << px << "," << py;
    EXPECT_EQ(got.y(), want.d_dy) << px << "," << py;
  }
}

TEST(SnakeErrorCriterion, EqualsErrorCriterion) {
  std::mt19937 rng(13);
  std::normal_distribution<double> n(0.0, 1.5);
  const core::PointSet map = square_points(40.0, 0.7);
  const detail::SnakeErrorCriterion error(map);
  for (const double r : {5.0, 38.0, 70.0, 400.0}) {  // inside, on, outside the map, far away
    Eigen::MatrixX2d snake = circle_points(3.0, -2.0, r, 97);
    for (Eigen::Index i = 0; i < snake.rows(); ++i) snake.row(i) += Eigen::RowVector2d(n(rng), n(rng));
    const core::PointSet s = snake;
    EXPECT_NEAR(error(snake), core::error_criterion(s, map).error, 1e-12) << "r=" << r;
  }
}

// ---- re-spacing ----------------------------------------------------------------
TEST(Respace, AllGapsWithinBand) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-3.0, 3.0);
  for (int trial = 0; trial < 20; ++trial) {
    // A wobbly closed curve with very uneven spacing.
    const int n = 50 + 10 * trial;
    Eigen::MatrixX2d p(n, 2);
    for (int i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * i / n;
      p.row(i) << (80 + jitter(rng)) * std::cos(a), (60 + jitter(rng)) * std::sin(a);
    }
    respace_closed_curve(p, 2.0, 4.0);
    ASSERT_GE(p.rows(), 3);
    for (Eigen::Index i = 0; i < p.rows(); ++i) {
      const double g = (p.row((i + 1) % p.rows()) - p.row(i)).norm();
      EXPECT_GE(g, 2.0) << "trial " << trial << " gap " << i;
      EXPECT_LE(g, 4.0 + 1e-12) << "trial " << trial << " gap " << i;
    }
  }
}

TEST(Respace, UniformCurveUnchanged) {
  Eigen::MatrixX2d p = circle_points(0, 0, 100, 200);  // gaps ≈ 3.14
  const Eigen::MatrixX2d before = p;
  EXPECT_FALSE(respace_closed_curve(p, 2.0, 4.0));
  EXPECT_EQ(p, before);
}

// ---- snake fits: inputs built from a known answer ---------------------------------
TEST(Snake, ConvergesToCircle) {
  const double r = 100.0;
  const core::PointSet map = circle_points(0, 0, r, 720);
  SnakeGrid grid;
  grid.geometry = core::GridGeometry{-150, -150, 1.0, 301, 301};  // 1 px = 1 unit
  const SnakeResult res = fit_snake(map, {}, {}, grid);
  double mean_radial = 0;
  for (Eigen::Index i = 0; i < res.points.rows(); ++i) mean_radial += std::abs(res.points.row(i).norm() - r);
  mean_radial /= static_cast<double>(res.points.rows());
  EXPECT_LT(mean_radial, kCircleRadialTol);
  EXPECT_EQ(res.iterations, 250);
  EXPECT_EQ(res.error_history_px.size(), 251u);
  EXPECT_LT(res.error_px, 1.0);
}

TEST(Snake, SquareSidesAwayFromCorners) {
  const double half = 80.0;
  const core::PointSet map = square_points(half, 0.5);
  const SnakeResult res = fit_snake(map);
  const double res_px = res.grid.resolution;
  int checked = 0;
  for (Eigen::Index i = 0; i < res.points.rows(); ++i) {
    const double x = std::abs(res.points(i, 0)), y = std::abs(res.points(i, 1));
    if (std::min(x, y) > 0.6 * half) continue;  // within 0.4·half of a corner: skip
    const double side_dist_px = std::abs(std::max(x, y) - half) / res_px;
    EXPECT_LT(side_dist_px, kSquareSideTol) << "point (" << x << ", " << y << ")";
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(Snake, KeepBestReturnsLeastErrorIterate) {
  const core::PointSet map = square_points(50.0, 1.0);
  SnakeOptions o;
  o.iterations = 120;
  const SnakeResult best = fit_snake(map, o);
  const auto& h = best.error_history_px;
  ASSERT_EQ(h.size(), 121u);
  const auto it = std::min_element(h.begin(), h.end());
  EXPECT_EQ(best.best_iteration, static_cast<int>(it - h.begin()));
  EXPECT_DOUBLE_EQ(best.error_px, *it);
  EXPECT_DOUBLE_EQ(best.error, *it * best.grid.resolution);
  // Running exactly best_iteration steps without keep_best gives the same curve.
  o.keep_best = false;
  o.iterations = best.best_iteration;
  const SnakeResult last = fit_snake(map, o);
  ASSERT_EQ(last.points.rows(), best.points.rows());
  EXPECT_LT((last.points - best.points).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Snake, ErrorThresholdStopsEarly) {
  const core::PointSet map = circle_points(0, 0, 100, 720);
  SnakeOptions o;
  o.error_threshold = 1e9;  // met by the initial curve
  const SnakeResult res = fit_snake(map, o);
  EXPECT_EQ(res.iterations, 0);
  EXPECT_EQ(res.termination, SnakeTermination::kErrorThreshold);
  EXPECT_TRUE(res.converged);
}

// ---- bad inputs name the field ---------------------------------------------------
void expect_throw_naming(const std::function<void()>& f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one naming " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(Snake, BadInputsThrow) {
  const core::PointSet map = circle_points(0, 0, 100, 100);
  expect_throw_naming([] { fit_snake(core::PointSet(0, 2)); }, "map_points");
  SnakeOptions nan_alpha;
  nan_alpha.alpha = std::numeric_limits<double>::quiet_NaN();
  expect_throw_naming([&] { fit_snake(map, nan_alpha); }, "alpha");
  SnakeOptions neg_iter;
  neg_iter.iterations = -1;
  expect_throw_naming([&] { fit_snake(map, neg_iter); }, "iterations");
  SnakeOptions spacing;
  spacing.max_spacing = 3.0;
  expect_throw_naming([&] { spacing.Validate(); }, "max_spacing");
  SnakeInit small;
  small.centre = Eigen::Vector2d(0, 0);
  small.radius = 50.0;
  small.require_enclosing = true;
  expect_throw_naming([&] { fit_snake(map, {}, small); }, "radius");
  small.require_enclosing = false;  // inside initialisation is allowed when not asked
  EXPECT_NO_THROW(fit_snake(map, {}, small));
}

// ---- skimage mode: invariants (the point-for-point check is a python script) ------
TEST(Snake, UnstableStepStopsAsDivergedWithTheBestIterate) {
  // γ ≪ κ: the explicit force step overshoots and re-spacing multiplies the points about
  // 3× per step; without the growth limit this ran out of memory within ten steps.
  const core::PointSet map = square_points(40.0, 0.7);
  SnakeOptions o;
  o.alpha = 1, o.beta = 1, o.gamma = 0.03, o.kappa = 7.2;
  const SnakeResult r = fit_snake(map, o);
  EXPECT_EQ(r.termination, SnakeTermination::kDiverged);
  EXPECT_LT(r.iterations, 20);
  EXPECT_TRUE(std::isfinite(r.error));
  EXPECT_LE(r.points.rows(), 10 * 200);
  o.max_point_growth = -1;
  EXPECT_THROW(fit_snake(map, o), core::OptionError);
}

TEST(Snake, SkimageModeKeepsPointCount) {
  const core::PointSet map = circle_points(0, 0, 100, 720);
  SnakeOptions o;
  o.skimage_compatible = true;
  SnakeInit init;
  init.point_count = 200;
  const SnakeResult res = fit_snake(map, o, init);
  EXPECT_EQ(res.points.rows(), 200);
  EXPECT_EQ(res.best_iteration, res.iterations);
  EXPECT_LE(res.iterations, 250);
}

}  // namespace
}  // namespace isense::mapfit
