#include "isense/core/error_criterion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace isense::core {
namespace {

constexpr double kExact = 1e-12;  // closed-form answers, double rounding only

PointSet pts(std::initializer_list<std::initializer_list<double>> rows) {
  PointSet p(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.begin()->size()));
  Eigen::Index i = 0;
  for (auto r : rows) {
    Eigen::Index j = 0;
    for (double v : r) p(i, j++) = v;
    ++i;
  }
  return p;
}

PointSet random_points(int n, int dim, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  PointSet p(n, dim);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) p(i, d) = u(rng);
  return p;
}

double brute_directed(const PointSet& a, const PointSet& b) {
  double s = 0;
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    double best = INFINITY;
    for (Eigen::Index j = 0; j < b.rows(); ++j) best = std::min(best, (a.row(i) - b.row(j)).norm());
    s += best;
  }
  return s / static_cast<double>(a.rows());
}

TEST(ErrorCriterion, HandComputedExample) {
  // P = {(0,0),(1,0)}, Q = {(0,1)}: P→Q = (1 + √2)/2, Q→P = 1.
  const auto r = error_criterion(pts({{0, 0}, {1, 0}}), pts({{0, 1}}));
  EXPECT_NEAR(r.a_to_b, (1 + std::sqrt(2.0)) / 2, kExact);
  EXPECT_NEAR(r.b_to_a, 1.0, kExact);
  EXPECT_NEAR(r.error, (1 + (1 + std::sqrt(2.0)) / 2) / 2, kExact);
}

TEST(ErrorCriterion, ZeroForIdenticalSets) {
  std::mt19937_64 rng(1);
  const PointSet p = random_points(500, 2, rng);
  EXPECT_EQ(error_criterion(p, p).error, 0.0);
}

TEST(ErrorCriterion, Symmetric) {
  std::mt19937_64 rng(2);
  const PointSet p = random_points(300, 2, rng), q = random_points(170, 2, rng);
  const auto pq = error_criterion(p, q), qp = error_criterion(q, p);
  EXPECT_NEAR(pq.error, qp.error, kExact);
  EXPECT_NEAR(pq.a_to_b, qp.b_to_a, kExact);
}

TEST(ErrorCriterion, StrictSubsetHasPositiveError) {
  const PointSet p = pts({{0, 0}, {1, 0}, {2, 0}, {5, 5}});
  const PointSet q = pts({{0, 0}, {1, 0}});
  const auto r = error_criterion(p, q);
  EXPECT_EQ(r.b_to_a, 0.0);  // Q ⊂ P: the asymmetric term alone would be blind to it
  EXPECT_GT(r.a_to_b, 0.0);
  EXPECT_GT(r.error, 0.0);
  // P→Q by hand: 0, 0, 1, dist((5,5),(1,0)) = √41.
  EXPECT_NEAR(r.a_to_b, (1 + std::sqrt(41.0)) / 4, kExact);
}

TEST(ErrorCriterion, ThreeDimensionalHandExample) {
  // A = {(0,0,0)}, B = {(1,2,2), (0,0,3)}: A→B = 3, B→A = (3 + 3)/2.
  const auto r = error_criterion(pts({{0, 0, 0}}), pts({{1, 2, 2}, {0, 0, 3}}));
  EXPECT_NEAR(r.a_to_b, 3.0, kExact);
  EXPECT_NEAR(r.b_to_a, 3.0, kExact);
}

TEST(ErrorCriterion, MatchesBruteForceIn2DAnd3D) {
  std::mt19937_64 rng(3);
  for (int dim : {2, 3}) {
    for (int trial = 0; trial < 5; ++trial) {
      const PointSet a = random_points(200 + 37 * trial, dim, rng), b = random_points(150, dim, rng);
      ErrorCriterionOptions opt;
      opt.threads = 2;
      const auto r = error_criterion(a, b, opt);
      EXPECT_NEAR(r.a_to_b, brute_directed(a, b), kExact);
      EXPECT_NEAR(r.b_to_a, brute_directed(b, a), kExact);
    }
  }
}

TEST(ErrorCriterion, MatchesBruteForceOnDegenerateAndClusteredSets) {
  // The 2-D bucket grid's hard cases: points on a line (degenerate box), coincident
  // points, far outliers (queries beyond the ring limit use the k-d tree fallback).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  PointSet line(400, 2), cluster(300, 2), same = PointSet::Constant(50, 2, 0.25);
  for (int i = 0; i < 400; ++i) line(i, 0) = u(rng), line(i, 1) = 0.5;
  for (int i = 0; i < 300; ++i) {
    const bool far = i % 50 == 0;
    cluster(i, 0) = far ? 1e4 * u(rng) : 0.01 * u(rng);
    cluster(i, 1) = far ? -1e4 * u(rng) : 0.01 * u(rng);
  }
  const std::vector<const PointSet*> sets = {&line, &cluster, &same};
  for (const PointSet* a : sets)
    for (const PointSet* b : sets) {
      const auto r = error_criterion(*a, *b);
      EXPECT_NEAR(r.a_to_b, brute_directed(*a, *b), 1e-9 * (1 + r.a_to_b));
      EXPECT_NEAR(r.b_to_a, brute_directed(*b, *a), 1e-9 * (1 + r.b_to_a));
    }
}

TEST(ErrorCriterion, MatchesBruteForceForQueriesOnCellSidesAndOutsideTheBox) {
  // The bucket grid stops once the query's distance to the scanned block's open sides
  // exceeds the best found: queries exactly on cell boundaries, just inside and outside
  // the points' box, and a curve with points on grid lines probe that bound.
  PointSet curve(360, 2);
  for (int i = 0; i < 360; ++i) {
    const double t = 2 * 3.141592653589793 * i / 360;
    curve.row(i) << std::round(40 * std::cos(t)), 25 * std::sin(t);
  }
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<int> k(-60, 60);
  PointSet queries(2000, 2);
  for (int i = 0; i < 2000; ++i) queries.row(i) << 0.5 * k(rng), 0.5 * k(rng);  // on a half-unit lattice
  const auto r = error_criterion(queries, curve);
  EXPECT_NEAR(r.a_to_b, brute_directed(queries, curve), kExact);
  EXPECT_NEAR(r.b_to_a, brute_directed(curve, queries), kExact);
}

TEST(ErrorCriterion, PolylineDistancesGoToSegmentsNotVertices) {
  // Unit square as a closed polyline; A = its centre: A→B = 0.5 (to the edge midpoints,
  // not 0.5·√2 to the corners).
  const PointSet square = pts({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  ErrorCriterionOptions opt;
  opt.polyline_b = true;
  const auto r = error_criterion(pts({{0.5, 0.5}}), square, opt);
  EXPECT_NEAR(r.a_to_b, 0.5, kExact);
  // B→A: mean over the perimeter of the distance to the centre; per unit edge
  // ∫_{-h}^{h} sqrt(u² + h²) du = h²(√2 + asinh 1) with h = ½.
  const double h = 0.5;
  const double mean = h * h * (std::sqrt(2.0) + std::asinh(1.0));
  EXPECT_NEAR(r.b_to_a, mean, 1e-8);
}

TEST(ErrorCriterion, PolylineMatchesBruteForceSegments) {
  std::mt19937_64 rng(4);
  const PointSet a = random_points(300, 2, rng);
  PointSet b(40, 2);  // a closed curve with very uneven segment lengths
  for (int i = 0; i < 40; ++i) {
    const double t = 2 * M_PI * std::pow(i / 40.0, 2.0);
    b(i, 0) = 0.8 * std::cos(t);
    b(i, 1) = 0.6 * std::sin(t);
  }
  ErrorCriterionOptions opt;
  opt.polyline_b = true;
  const auto r = error_criterion(a, b, opt);
  double sum = 0;
  for (int i = 0; i < a.rows(); ++i) {
    double best = INFINITY;
    for (int j = 0; j < 40; ++j) {
      const Eigen::RowVector2d p = a.row(i), s = b.row(j), e = b.row((j + 1) % 40);
      const double t = std::clamp((p - s).dot(e - s) / (e - s).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (s + t * (e - s) - p).norm());
    }
    sum += best;
  }
  EXPECT_NEAR(r.a_to_b, sum / static_cast<double>(a.rows()), kExact);
  // Midpoint-rule line integral of D_A over the curve (Eq. 2.20).
  double integral = 0, length = 0;
  for (int j = 0; j < 40; ++j) {
    const Eigen::RowVector2d s = b.row(j), e = b.row((j + 1) % 40);
    const double len = (e - s).norm();
    for (int k = 0; k < 2000; ++k) {
      const Eigen::RowVector2d q = s + (k + 0.5) / 2000.0 * (e - s);
      double best = INFINITY;
      for (int i = 0; i < a.rows(); ++i) best = std::min(best, (a.row(i) - q).norm());
      integral += best * len / 2000.0;
    }
    length += len;
  }
  EXPECT_NEAR(r.b_to_a, integral / length, 1e-5);  // midpoint rule error, h = len/2000
}

TEST(ErrorCriterion, RejectsBadInput) {
  const PointSet empty(0, 2);
  EXPECT_THROW(error_criterion(empty, pts({{0, 0}})), std::invalid_argument);
  EXPECT_THROW(error_criterion(pts({{0, 0}}), pts({{0, 0, 0}})), std::invalid_argument);
  EXPECT_THROW(error_criterion(pts({{0, NAN}}), pts({{0, 0}})), std::invalid_argument);
  ErrorCriterionOptions opt;
  opt.polyline_b = true;
  EXPECT_THROW(error_criterion(pts({{0, 0}}), pts({{1, 1}}), opt), std::invalid_argument);
}

}  // namespace
}  // namespace isense::core
