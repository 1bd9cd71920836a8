#include "mapfit/cyclic_banded.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace isense::mapfit::detail {

Eigen::MatrixXd dense_cyclic_pentadiagonal(std::size_t n, double d, double e, double f) {
  const auto m = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    a(i, i) += d;
    a(i, (i + 1) % m) += e;
    a(i, (i + m - 1) % m) += e;
    a(i, (i + 2) % m) += f;
    a(i, (i + 2 * m - 2) % m) += f;
  }
  return a;
}

// B (the banded part, corners dropped) of the snake matrix γI + α(−L) + βL² equals
// γI + αT + βT² + β(e₀e₀ᵀ + eₙ₋₁eₙ₋₁ᵀ) with T = tridiag(−1, 2, −1) SPD, so B is SPD and
// LDLᵀ without pivoting is stable. The corners are M − B = U K Uᵀ with U the unit
// columns of rows {0, 1, n−2, n−1}; Woodbury: M⁻¹r = y − Z (I + K UᵀZ)⁻¹ K Uᵀy, y = B⁻¹r.
CyclicPentadiagonal::CyclicPentadiagonal(std::size_t n, double d, double e, double f) : n_(n) {
  if (n < 1) throw std::invalid_argument("CyclicPentadiagonal: n must be >= 1");
  if (n < 5) {
    const Eigen::MatrixXd a = dense_cyclic_pentadiagonal(n, d, e, f);
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
    if (!lu.isInvertible()) throw std::invalid_argument("CyclicPentadiagonal: singular matrix");
    dense_inverse_ = lu.inverse();  // at most 4×4
    return;
  }
  dinv_.assign(n, 0.0);
  l1_.assign(n, 0.0);
  l2_.assign(n, 0.0);
  std::vector<double> dd(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i >= 2) l2_[i] = f / dd[i - 2];
    if (i >= 1) l1_[i] = (e - (i >= 2 ? l2_[i] * l1_[i - 1] * dd[i - 2] : 0.0)) / dd[i - 1];
    dd[i] = d - (i >= 1 ? l1_[i] * l1_[i] * dd[i - 1] : 0.0) - (i >= 2 ? l2_[i] * l2_[i] * dd[i - 2] : 0.0);
    if (!(std::abs(dd[i]) > 1e-300) || !std::isfinite(dd[i]))
      throw std::invalid_argument("CyclicPentadiagonal: singular banded factorisation at row " +
                                  std::to_string(i));
    dinv_[i] = 1.0 / dd[i];
  }
  const Eigen::Index idx[4] = {0, 1, static_cast<Eigen::Index>(n) - 2, static_cast<Eigen::Index>(n) - 1};
  // Z = B⁻¹U: row-major storage is exactly the interleaved layout of banded_solve<4>.
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> z =
      Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor>::Zero(static_cast<Eigen::Index>(n), 4);
  for (int c = 0; c < 4; ++c) z(idx[c], c) = 1.0;
  banded_solve<4>(z.data());
  z_ = z;
  Eigen::Matrix4d k = Eigen::Matrix4d::Zero();
  k(0, 2) = k(2, 0) = f;  // M(0, n−2)
  k(0, 3) = k(3, 0) = e;  // M(0, n−1)
  k(1, 3) = k(3, 1) = f;  // M(1, n−1)
  Eigen::Matrix4d utz;
  for (int r = 0; r < 4; ++r) utz.row(r) = z_.row(idx[r]);
  const Eigen::Matrix4d s = Eigen::Matrix4d::Identity() + k * utz;
  const Eigen::FullPivLU<Eigen::Matrix4d> lu(s);
  if (!lu.isInvertible()) throw std::invalid_argument("CyclicPentadiagonal: singular capacitance matrix");
  g_ = lu.solve(k);
}

template <int K>
void CyclicPentadiagonal::banded_solve(double* r) const {
  const std::size_t n = n_;  // ≥ 5 here
  for (int k = 0; k < K; ++k) r[K + k] -= l1_[1] * r[k];
  for (std::size_t i = 2; i < n; ++i)
    for (int k = 0; k < K; ++k) r[i * K + k] -= l1_[i] * r[(i - 1) * K + k] + l2_[i] * r[(i - 2) * K + k];
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < K; ++k) r[i * K + k] *= dinv_[i];
  for (int k = 0; k < K; ++k) r[(n - 2) * K + k] -= l1_[n - 1] * r[(n - 1) * K + k];
  for (std::size_t i = n - 2; i-- > 0;)
    for (int k = 0; k < K; ++k) r[i * K + k] -= l1_[i + 1] * r[(i + 1) * K + k] + l2_[i + 2] * r[(i + 2) * K + k];
}

void CyclicPentadiagonal::solve(Eigen::Ref<Eigen::VectorXd> rhs) const {
  if (static_cast<std::size_t>(rhs.size()) != n_)
    throw std::invalid_argument("CyclicPentadiagonal::solve: rhs size mismatch");
  if (n_ < 5) {
    const Eigen::VectorXd x = dense_inverse_ * rhs;
    rhs = x;
    return;
  }
  banded_solve<1>(rhs.data());
  const Eigen::Index m = static_cast<Eigen::Index>(n_);
  const Eigen::Vector4d uy(rhs[0], rhs[1], rhs[m - 2], rhs[m - 1]);
  const Eigen::Vector4d w = g_ * uy;
  rhs.noalias() -= z_ * w;
}

void CyclicPentadiagonal::solve(Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> y) const {
  if (static_cast<std::size_t>(x.size()) != n_ || static_cast<std::size_t>(y.size()) != n_)
    throw std::invalid_argument("CyclicPentadiagonal::solve: rhs size mismatch");
  if (n_ < 5) {
    solve(x);
    solve(y);
    return;
  }
  const Eigen::Index m = static_cast<Eigen::Index>(n_);
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> xy(m, 2);
  xy.col(0) = x;
  xy.col(1) = y;
  banded_solve<2>(xy.data());
  Eigen::Matrix<double, 4, 2> uy;
  uy << xy.row(0), xy.row(1), xy.row(m - 2), xy.row(m - 1);
  const Eigen::Matrix<double, 4, 2> w = g_ * uy;
  x.noalias() = xy.col(0) - z_ * w.col(0);
  y.noalias() = xy.col(1) - z_ * w.col(1);
}

QuadraticSpline2D::Axis QuadraticSpline2D::make_axis(std::size_t m) {
  Axis a;
  a.m = m;
  a.t.assign(m + 3, 0.0);
  const double end = static_cast<double>(m - 1);
  for (std::size_t i = 3; i < m; ++i) a.t[i] = static_cast<double>(i) - 1.5;  // (x_{j−1} + x_j)/2
  for (std::size_t i = m; i < m + 3; ++i) a.t[i] = end;
  return a;
}

std::size_t QuadraticSpline2D::Axis::basis(double x, double b[3], double db[3]) const {
  x = std::clamp(x, 0.0, static_cast<double>(m - 1));
  std::size_t l = 2;
  // Knots are 0,0,0,1.5,2.5,…: jump near the interval, then settle (fpbisp's search).
  if (x >= 1.5) l = std::min<std::size_t>(m - 1, static_cast<std::size_t>(std::floor(x + 0.5)) + 1);
  while (l > 2 && x < t[l]) --l;
  while (l < m - 1 && x >= t[l + 1]) ++l;
  // Cox–de Boor, degree 1 then 2 (de Boor's BSPLVB).
  const double dl1 = x - t[l], dr1 = t[l + 1] - x;
  const double dl2 = x - t[l - 1], dr2 = t[l + 2] - x;
  double b1[2];  // degree-1 basis B_{l−1,1}, B_{l,1}
  const double h = t[l + 1] - t[l];
  b1[0] = dr1 / h;
  b1[1] = dl1 / h;
  const double h0 = t[l + 1] - t[l - 1], h1 = t[l + 2] - t[l];
  b[0] = dr1 * b1[0] / h0;
  b[1] = dl2 * b1[0] / h0 + dr2 * b1[1] / h1;
  b[2] = dl1 * b1[1] / h1;
  // B'_{i,2} = 2 (B_{i,1}/(t_{i+2} − t_i) − B_{i+1,1}/(t_{i+3} − t_{i+1})).
  db[0] = -2.0 * b1[0] / h0;
  db[1] = 2.0 * (b1[0] / h0 - b1[1] / h1);
  db[2] = 2.0 * b1[1] / h1;
  return l;
}

namespace {
/// The Thomas algorithm's elimination for one tridiagonal matrix (bands lo, di, up), which
/// every line of an axis shares: computed once per axis, applied to all lines.
struct Thomas {
  std::vector<double> lo, cp, den;
  Thomas(const std::vector<double>& l, const std::vector<double>& di, const std::vector<double>& up)
      : lo(l), cp(di.size()), den(di.size()) {
    const std::size_t m = di.size();
    den[0] = di[0];
    cp[0] = up[0] / di[0];
    for (std::size_t j = 1; j < m; ++j) {
      den[j] = di[j] - lo[j] * cp[j - 1];
      cp[j] = up[j] / den[j];
    }
  }
  /// One line data[j·step], j < m, in place.
  void solve_line(double* data, std::size_t step) const {
    const std::size_t m = den.size();
    data[0] = data[0] / den[0];
    for (std::size_t j = 1; j < m; ++j) data[j * step] = (data[j * step] - lo[j] * data[(j - 1) * step]) / den[j];
    for (std::size_t j = m - 1; j-- > 0;) data[j * step] = data[j * step] - cp[j] * data[(j + 1) * step];
  }
  /// Every column of a row-major rows × cols block at once (rows == m): the same
  /// operations as solve_line per column, swept row by row so the inner loop is contiguous.
  void solve_columns(double* data, std::size_t cols) const {
    const std::size_t m = den.size();
    for (std::size_t c = 0; c < cols; ++c) data[c] = data[c] / den[0];
    for (std::size_t j = 1; j < m; ++j) {
      double* row = data + j * cols;
      const double* prev = row - cols;
      for (std::size_t c = 0; c < cols; ++c) row[c] = (row[c] - lo[j] * prev[c]) / den[j];
    }
    for (std::size_t j = m - 1; j-- > 0;) {
      double* row = data + j * cols;
      const double* next = row + cols;
      for (std::size_t c = 0; c < cols; ++c) row[c] = row[c] - cp[j] * next[c];
    }
  }
};

}  // namespace

QuadraticSpline2D::QuadraticSpline2D(const core::Grid<double>& image) {
  if (image.values.size() != image.rows() * image.cols())
    throw std::invalid_argument("QuadraticSpline2D: image values do not match its shape");
  assign(image.values.data(), image.rows(), image.cols(), 1.0);
}

void QuadraticSpline2D::assign(const double* values, std::size_t rows, std::size_t cols, double scale) {
  if (rows < 3 || cols < 3) throw std::invalid_argument("QuadraticSpline2D: image must be at least 3x3");
  ax_ = make_axis(cols);
  ay_ = make_axis(rows);
  // Bands of an axis's collocation matrix: row j holds B_{j−1}, B_j, B_{j+1} at x = j.
  auto collocation = [&](const Axis& a) {
    std::vector<double> lo(a.m, 0.0), di(a.m, 0.0), up(a.m, 0.0);
    for (std::size_t j = 0; j < a.m; ++j) {
      double b[3], db[3];
      const std::size_t l = a.basis(static_cast<double>(j), b, db);
      for (std::size_t k = 0; k < 3; ++k) {
        const std::size_t col = l - 2 + k;
        if (col + 1 == j) lo[j] = b[k];
        else if (col == j) di[j] = b[k];
        else if (col == j + 1) up[j] = b[k];
        else if (b[k] != 0.0) throw std::logic_error("QuadraticSpline2D: collocation not tridiagonal");
      }
    }
    return Thomas(lo, di, up);
  };
  c_.resize(rows * cols);
  for (std::size_t i = 0; i < rows * cols; ++i) c_[i] = scale * values[i];
  const Thomas tx = collocation(ax_);
  for (std::size_t r = 0; r < rows; ++r) tx.solve_line(c_.data() + r * cols, 1);
  collocation(ay_).solve_columns(c_.data(), cols);
}

Eigen::Vector2d QuadraticSpline2D::gradient(double x, double y) const {
  double bx[3], dbx[3], by[3], dby[3];
  const std::size_t lx = ax_.basis(x, bx, dbx), ly = ay_.basis(y, by, dby);
  const std::size_t cols = ax_.m;
  double gx = 0, gy = 0;
  for (int j = 0; j < 3; ++j) {
    const double* row = c_.data() + (ly - 2 + static_cast<std::size_t>(j)) * cols + (lx - 2);
    double sx = 0, sv = 0;
    for (int i = 0; i < 3; ++i) {
      sx += row[i] * dbx[i];
      sv += row[i] * bx[i];
    }
    gx += sx * by[j];
    gy += sv * dby[j];
  }
  return {gx, gy};
}

}  // namespace isense::mapfit::detail
