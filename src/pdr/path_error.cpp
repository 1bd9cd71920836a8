#include "isense/pdr/path_error.hpp"

#include <cmath>
#include <stdexcept>

#include "isense/core/error_criterion.hpp"
#include "isense/pdr/dead_reckoning.hpp"

namespace isense::pdr {

Eigen::MatrixX3d resample_by_length(const Eigen::MatrixX3d& path, double spacing) {
  if (path.rows() == 0) throw std::invalid_argument("resample_by_length: empty path");
  if (!(spacing > 0)) throw std::invalid_argument("resample_by_length: spacing must be > 0");
  std::vector<Eigen::RowVector3d> out{path.row(0)};
  double carry = 0;  // length walked since the last emitted point
  for (Eigen::Index i = 1; i < path.rows(); ++i) {
    const Eigen::RowVector3d a = path.row(i - 1), b = path.row(i);
    const double len = (b - a).norm();
    if (len == 0) continue;
    double s = spacing - carry;  // distance along this segment of the next point
    while (s <= len) {
      out.push_back(a + (b - a) * (s / len));
      s += spacing;
    }
    carry = len - (s - spacing);
  }
  if ((out.back() - path.row(path.rows() - 1)).norm() > 1e-12) out.push_back(path.row(path.rows() - 1));
  Eigen::MatrixX3d m(static_cast<Eigen::Index>(out.size()), 3);
  for (std::size_t i = 0; i < out.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = out[i];
  return m;
}

namespace {
Eigen::MatrixX3d truth_at(const Truth& truth, const Eigen::VectorXd& time) {
  Eigen::MatrixX3d p(time.size(), 3);
  for (int c = 0; c < 3; ++c) p.col(c) = interpolate(truth.time, truth.position.col(c), time);
  return p;
}
}  // namespace

PathErrors path_errors(const Truth& truth, const Eigen::VectorXd& time, const Eigen::MatrixX3d& estimate,
                       const PathErrorOptions& o) {
  truth.Validate("truth");
  if (time.size() != estimate.rows() || time.size() < 2)
    throw std::invalid_argument("path_errors: the estimate needs >= 2 samples, one per time stamp");
  if (!estimate.allFinite()) throw std::invalid_argument("path_errors: non-finite estimate");
  if (o.dimension != 2 && o.dimension != 3) throw std::invalid_argument("path_errors: dimension must be 2 or 3");
  const int d = o.dimension;
  Eigen::MatrixX3d t = truth.position, e = estimate;
  if (d == 2) t.col(2).setZero(), e.col(2).setZero();
  PathErrors r;
  r.path_length_m = Truth{truth.time, t, {}}.path_length();
  const core::PointSet a = resample_by_length(t, o.spacing_m).leftCols(d);
  const core::PointSet b = resample_by_length(e, o.spacing_m).leftCols(d);
  r.error_m = core::error_criterion(a, b).error;
  r.error_cm_per_m = r.path_length_m > 0 ? 100.0 * r.error_m / r.path_length_m : 0.0;
  const Eigen::MatrixX3d ta = truth_at(Truth{truth.time, t, {}}, time);
  const Eigen::VectorXd dist = (ta - e).rowwise().norm();
  r.rms_m = std::sqrt(dist.squaredNorm() / static_cast<double>(dist.size()));
  r.final_m = dist[dist.size() - 1];
  return r;
}

double update_error_cm_per_m(const Truth& truth, const Eigen::VectorXd& time, const std::vector<PositionUpdate>& updates,
                             int dimension) {
  if (updates.empty()) return 0.0;
  const Eigen::MatrixX3d p = truth_at(truth, time);
  // Cumulative true distance along the truth interpolated at `time`.
  Eigen::VectorXd walked = Eigen::VectorXd::Zero(time.size());
  for (Eigen::Index k = 1; k < time.size(); ++k) walked[k] = walked[k - 1] + (p.row(k) - p.row(k - 1)).head(dimension).norm();
  double sum = 0;
  std::size_t prev = 0;
  for (const PositionUpdate& u : updates) {
    const auto k = static_cast<Eigen::Index>(u.index);
    const double since = walked[k] - walked[static_cast<Eigen::Index>(prev)];
    const double err = (u.forward - p.row(k).transpose()).head(dimension).norm();
    sum += since > 0 ? 100.0 * err / since : 0.0;
    prev = u.index;
  }
  return sum / static_cast<double>(updates.size());
}

}  // namespace isense::pdr
