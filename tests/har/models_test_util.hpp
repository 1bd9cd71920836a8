#pragma once
/// Naive references for the fast classifiers: the O(n²) DTW recursion, brute-force k-NN
/// and 1-NN-DTW; small literal matrices and label vectors.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <utility>
#include <vector>

namespace isense::har::testing {

/// A matrix written row by row: rows({{1, 2}, {3, 4}}).
inline Eigen::MatrixXd rows(std::initializer_list<std::initializer_list<double>> r) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(r.size()), static_cast<Eigen::Index>(r.begin()->size()));
  Eigen::Index i = 0;
  for (const auto& row : r) {
    Eigen::Index j = 0;
    for (double v : row) m(i, j++) = v;
    ++i;
  }
  return m;
}

inline Eigen::VectorXi labels(std::initializer_list<int> l) {
  Eigen::VectorXi v(static_cast<Eigen::Index>(l.size()));
  Eigen::Index i = 0;
  for (int x : l) v[i++] = x;
  return v;
}

/// D(i,j) = |a_i − b_j| + min(D(i−1,j−1), D(i−1,j), D(i,j−1)), +∞ outside |i−j| ≤ w.
inline double naive_dtw(const std::vector<double>& a, const std::vector<double>& b, int w) {
  const int n = static_cast<int>(a.size());
  if (w < 0) w = n;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> D(n, std::vector<double>(n, inf));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (std::abs(i - j) > w) continue;
      const double c = std::abs(a[i] - b[j]);
      if (i == 0 && j == 0) {
        D[i][j] = c;
        continue;
      }
      const double diag = i > 0 && j > 0 ? D[i - 1][j - 1] : inf;
      const double up = i > 0 ? D[i - 1][j] : inf;
      const double left = j > 0 ? D[i][j - 1] : inf;
      D[i][j] = c + std::min({diag, up, left});
    }
  return D[n - 1][n - 1];
}

inline std::vector<double> row_vector(const Eigen::MatrixXd& X, Eigen::Index r) {
  std::vector<double> v(static_cast<std::size_t>(X.cols()));
  for (Eigen::Index f = 0; f < X.cols(); ++f) v[static_cast<std::size_t>(f)] = X(r, f);
  return v;
}

/// k nearest rows of T to q by exact squared distance (summed in feature order), ties by index.
inline std::vector<std::pair<double, Eigen::Index>> brute_knn(const Eigen::MatrixXd& T,
                                                              const Eigen::MatrixXd& Q,
                                                              Eigen::Index qi, int k) {
  std::vector<std::pair<double, Eigen::Index>> d;
  for (Eigen::Index j = 0; j < T.rows(); ++j) {
    double s = 0.0;
    for (Eigen::Index f = 0; f < T.cols(); ++f) s += (Q(qi, f) - T(j, f)) * (Q(qi, f) - T(j, f));
    d.emplace_back(s, j);
  }
  std::sort(d.begin(), d.end());
  d.resize(std::min<std::size_t>(d.size(), static_cast<std::size_t>(k)));
  return d;
}

}  // namespace isense::har::testing
