#pragma once
// O(N) solver for the snake's cyclic symmetric penta-diagonal system (A + γI) x = r of
// thesis Eqs. (2.10)–(2.11) (private to mapfit).
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "isense/core/grid.hpp"

namespace isense::mapfit::detail {

/// The n×n circulant symmetric matrix with d on the diagonal, e on the first and f on
/// the second off-diagonals, wrapping around (for n < 5 wrapped entries add up).
Eigen::MatrixXd dense_cyclic_pentadiagonal(std::size_t n, double d, double e, double f);

/// Factorises that matrix once in O(n) and solves with it in O(n) per right-hand side.
/// Method: LDLᵀ of the non-cyclic banded part B (SPD whenever the cyclic matrix is a
/// snake matrix αL + βL² + γI with γ > 0, see cyclic_banded.cpp), and the Woodbury
/// identity for the rank-4 corner terms. n < 5 falls back to a dense LDLᵀ.
class CyclicPentadiagonal {
 public:
  CyclicPentadiagonal() = default;
  /// Throws std::invalid_argument for n < 1 or a singular / indefinite factorisation.
  CyclicPentadiagonal(std::size_t n, double d, double e, double f);

  std::size_t size() const { return n_; }
  /// Solves in place: on return rhs holds x with M x = rhs_in. rhs.size() == size().
  void solve(Eigen::Ref<Eigen::VectorXd> rhs) const;
  /// Both coordinates of a snake at once: the two substitution chains interleaved, so
  /// their latencies overlap (the solve is latency-bound, not arithmetic-bound).
  void solve(Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> y) const;

 private:
  /// r ← B⁻¹ r for K right-hand sides stored interleaved, r[i·K + k].
  template <int K>
  void banded_solve(double* r) const;
  std::size_t n_ = 0;
  std::vector<double> dinv_, l1_, l2_;  // B = L D Lᵀ: L(i,i-1) = l1[i], L(i,i-2) = l2[i]
  Eigen::Matrix<double, Eigen::Dynamic, 4> z_;  // B⁻¹ U
  Eigen::Matrix4d g_;                           // (I + K Uᵀ B⁻¹ U)⁻¹ K
  Eigen::MatrixXd dense_inverse_;               // only for n < 5
};

/// scipy's RectBivariateSpline(arange(cols), arange(rows), image.T, kx=2, ky=2, s=0), the
/// force field of skimage's active_contour: the interpolating tensor quadratic spline
/// with FITPACK's knots for even degree (triple end knots, interior knots at the
/// midpoints between samples, fpregr), coefficients from two tridiagonal collocation
/// solves. Points outside [0, cols−1] × [0, rows−1] are clamped (FITPACK fpbisp).
class QuadraticSpline2D {
 public:
  QuadraticSpline2D() = default;
  /// image in pixel frame (row = y, col = x); rows, cols ≥ 3. Throws std::invalid_argument.
  explicit QuadraticSpline2D(const core::Grid<double>& image);
  /// Refits to scale · values (rows × cols, row-major), reusing this object's storage, so a
  /// thread fitting many snakes does not fault in a fresh coefficient grid each time.
  void assign(const double* values, std::size_t rows, std::size_t cols, double scale);
  /// (∂s/∂x, ∂s/∂y) at pixel coordinates (x = col, y = row).
  Eigen::Vector2d gradient(double x, double y) const;

 private:
  struct Axis {
    std::vector<double> t;  // knots, size m + 3
    std::size_t m = 0;
    /// Interval l (t[l] ≤ x < t[l+1], 2 ≤ l ≤ m−1), values and derivatives of B_{l−2..l}.
    std::size_t basis(double x, double b[3], double db[3]) const;
  };
  static Axis make_axis(std::size_t m);
  Axis ax_, ay_;
  std::vector<double> c_;  // coefficients, row-major [row (y) index][col (x) index]
};

}  // namespace isense::mapfit::detail
