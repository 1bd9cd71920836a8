#include "isense/core/error_criterion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "grid_nn.hpp"
#include "isense/core/kdtree.hpp"
#include "isense/core/parallel.hpp"

namespace isense::core {
namespace {

double mean_nearest(const KdTree& tree, const PointSet& queries, const KdTree& query_tree, unsigned threads) {
  const Eigen::VectorXd sq = tree.nearest_sq_dists(queries, threads, &query_tree.spatial_order());
  return sq.array().sqrt().mean();
}

/// 2-D: bucket-grid queries, about 3× faster than the k-d tree on 10⁵ points.
double mean_nearest_2d(const detail::GridNearest2D& index, const PointSet& queries, unsigned threads) {
  const std::size_t n = static_cast<std::size_t>(queries.rows());
  constexpr std::size_t kChunk = 8192;
  std::vector<double> partial((n + kChunk - 1) / kChunk, 0.0);
  parallel_for(partial.size(), [&](std::size_t c) {
    double sum = 0;
    for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
      const auto r = static_cast<Eigen::Index>(i);
      sum += std::sqrt(index.nearest_sq(queries(r, 0), queries(r, 1)));
    }
    partial[c] = sum;
  }, threads);
  double total = 0;
  for (double v : partial) total += v;
  return total / static_cast<double>(n);
}

/// Distance from p to segment [a, b] in 2-D or 3-D.
double point_segment_distance(const double* p, const double* a, const double* b, int dim) {
  double ab2 = 0, t = 0;
  for (int d = 0; d < dim; ++d) {
    ab2 += (b[d] - a[d]) * (b[d] - a[d]);
    t += (p[d] - a[d]) * (b[d] - a[d]);
  }
  t = ab2 > 0 ? std::clamp(t / ab2, 0.0, 1.0) : 0.0;
  double s = 0;
  for (int d = 0; d < dim; ++d) {
    const double c = a[d] + t * (b[d] - a[d]) - p[d];
    s += c * c;
  }
  return std::sqrt(s);
}

/// Nearest-point-on-polyline queries. Segments are cut into pieces no longer than
/// twice the median segment length and indexed by piece midpoints: a piece within
/// distance d of a query has its midpoint within d + L_max/2, so a radius search around
/// the nearest midpoint's distance finds the exact nearest piece.
class PolylineIndex {
 public:
  explicit PolylineIndex(const PointSet& vertices) : dim_(static_cast<int>(vertices.cols())) {
    const Eigen::Index n = vertices.rows();
    std::vector<double> lengths;
    for (Eigen::Index i = 0; i < n; ++i)
      lengths.push_back((vertices.row((i + 1) % n) - vertices.row(i)).norm());
    std::vector<double> sorted = lengths;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
    const double cap = std::max(2.0 * sorted[sorted.size() / 2], 1e-12);
    std::vector<double> a, b;
    for (Eigen::Index i = 0; i < n; ++i) {
      const int pieces = std::max(1, static_cast<int>(std::ceil(lengths[static_cast<std::size_t>(i)] / cap)));
      const Eigen::RowVectorXd p0 = vertices.row(i), p1 = vertices.row((i + 1) % n);
      for (int k = 0; k < pieces; ++k) {
        const Eigen::RowVectorXd s = p0 + (p1 - p0) * (double(k) / pieces);
        const Eigen::RowVectorXd e = p0 + (p1 - p0) * (double(k + 1) / pieces);
        a.insert(a.end(), s.data(), s.data() + dim_);
        b.insert(b.end(), e.data(), e.data() + dim_);
        max_piece_ = std::max(max_piece_, (e - s).norm());
      }
    }
    const Eigen::Index m = static_cast<Eigen::Index>(a.size()) / dim_;
    starts_ = Eigen::Map<PointSet>(a.data(), m, dim_);
    ends_ = Eigen::Map<PointSet>(b.data(), m, dim_);
    tree_ = std::make_unique<KdTree>(PointSet(0.5 * (starts_ + ends_)));
  }

  double distance(const double* p, std::vector<std::pair<std::size_t, double>>& scratch) const {
    const auto [nearest, sq] = tree_->nearest(p);
    double best = point_segment_distance(p, starts_.row(static_cast<Eigen::Index>(nearest)).data(),
                                         ends_.row(static_cast<Eigen::Index>(nearest)).data(), dim_);
    const double r = std::sqrt(sq) + 0.5 * max_piece_;
    radius(p, r, scratch);
    for (const auto& [i, d2] : scratch) {
      (void)d2;
      const auto row = static_cast<Eigen::Index>(i);
      best = std::min(best, point_segment_distance(p, starts_.row(row).data(), ends_.row(row).data(), dim_));
    }
    return best;
  }

 private:
  void radius(const double* p, double r, std::vector<std::pair<std::size_t, double>>& out) const {
    // Brute-force fallback is never needed: the tree answers k-NN; emulate a radius
    // search by growing k until the k-th neighbour is beyond r.
    out.clear();
    std::vector<std::size_t> idx;
    std::vector<double> d2;
    for (std::size_t k = 8;; k *= 2) {
      tree_->knn(p, k, idx, d2);
      if (d2.back() > r * r || idx.size() == tree_->size()) break;
    }
    for (std::size_t j = 0; j < idx.size(); ++j)
      if (d2[j] <= r * r) out.emplace_back(idx[j], d2[j]);
  }

  int dim_;
  PointSet starts_, ends_;
  double max_piece_ = 0;
  std::unique_ptr<KdTree> tree_;
};

/// ∫ D_A ds over segment [p0,p1] by adaptive Simpson (D_A is 1-Lipschitz with kinks).
double integrate_segment(const KdTree& tree_a, const Eigen::RowVectorXd& p0, const Eigen::RowVectorXd& p1,
                         double tolerance) {
  const double length = (p1 - p0).norm();
  if (length == 0) return 0;
  auto f = [&](double t) {
    const Eigen::RowVectorXd q = p0 + t * (p1 - p0);
    return std::sqrt(tree_a.nearest(q.data()).second);
  };
  struct Rec {
    static double run(const decltype(f)& g, double a, double b, double fa, double fm, double fb,
                      double whole, double tol, int depth) {
      const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
      const double flm = g(lm), frm = g(rm);
      const double left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
      if (depth <= 0 || std::abs(left + right - whole) <= 15 * tol)
        return left + right + (left + right - whole) / 15;
      return run(g, a, m, fa, flm, fm, left, tol / 2, depth - 1) +
             run(g, m, b, fm, frm, fb, right, tol / 2, depth - 1);
    }
  };
  const double fa = f(0), fm = f(0.5), fb = f(1);
  const double whole = (fa + 4 * fm + fb) / 6;
  return length * Rec::run(f, 0, 1, fa, fm, fb, whole, tolerance / length, 40);
}

}  // namespace

ErrorCriterionResult error_criterion(const PointSet& a, const PointSet& b,
                                     const ErrorCriterionOptions& options) {
  validate_point_set(a, "error_criterion: set A");
  validate_point_set(b, "error_criterion: set B");
  if (a.cols() != b.cols())
    throw std::invalid_argument("error_criterion: sets A and B differ in dimension (" +
                                std::to_string(a.cols()) + " vs " + std::to_string(b.cols()) + ")");
  ErrorCriterionResult r;
  if (!options.polyline_b && a.cols() == 2) {
    const detail::GridNearest2D index_a(a), index_b(b);
    r.a_to_b = mean_nearest_2d(index_b, a, options.threads);
    r.b_to_a = mean_nearest_2d(index_a, b, options.threads);
    r.error = 0.5 * (r.a_to_b + r.b_to_a);
    return r;
  }
  const KdTree tree_a(a);
  if (!options.polyline_b) {
    const KdTree tree_b(b);
    r.a_to_b = mean_nearest(tree_b, a, tree_a, options.threads);
    r.b_to_a = mean_nearest(tree_a, b, tree_b, options.threads);
  } else {
    if (b.rows() < 2) throw std::invalid_argument("error_criterion: a polyline B needs at least 2 points");
    const PolylineIndex poly(b);
    std::vector<double> d(static_cast<std::size_t>(a.rows()));
    parallel_for(d.size(), [&](std::size_t i) {
      thread_local std::vector<std::pair<std::size_t, double>> scratch;
      d[i] = poly.distance(a.row(static_cast<Eigen::Index>(i)).data(), scratch);
    }, options.threads);
    double sum = 0;
    for (double v : d) sum += v;
    r.a_to_b = sum / static_cast<double>(d.size());
    // Length-weighted mean of D_A over the closed curve (Eq. 2.20's line integral).
    const Eigen::Index n = b.rows();
    const double scale = std::max((a.colwise().maxCoeff() - a.colwise().minCoeff()).norm(), 1e-12);
    double integral = 0, total = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::RowVectorXd p0 = b.row(i), p1 = b.row((i + 1) % n);
      total += (p1 - p0).norm();
      integral += integrate_segment(tree_a, p0, p1, 1e-9 * scale * std::max((p1 - p0).norm(), 1e-12));
    }
    if (total == 0) throw std::invalid_argument("error_criterion: polyline B has zero length");
    r.b_to_a = integral / total;
  }
  r.error = 0.5 * (r.a_to_b + r.b_to_a);
  return r;
}

}  // namespace isense::core
