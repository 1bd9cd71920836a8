#include "isense/pdr/dead_reckoning.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "isense/core/error.hpp"
#include "isense/pdr/quaternion.hpp"

namespace isense::pdr {

void DeadReckoningOptions::Validate() const {
  stance.Validate();
  if (distance_foot && *distance_foot != BodyUnit::kLeftFoot && *distance_foot != BodyUnit::kRightFoot)
    throw core::OptionError("distance_foot", "must be left_foot or right_foot");
  if (gravity && !(std::isfinite(*gravity) && *gravity > 0)) throw core::OptionError("gravity", "must be finite and > 0");
  if (!std::isfinite(gravity_window_s) || !(gravity_window_s > 0)) throw core::OptionError("gravity_window_s", "must be > 0");
}

Eigen::VectorXd interpolate(const Eigen::VectorXd& t, const Eigen::VectorXd& v, const Eigen::VectorXd& at) {
  Eigen::VectorXd out(at.size());
  Eigen::Index j = 0;
  const Eigen::Index n = t.size();
  for (Eigen::Index i = 0; i < at.size(); ++i) {
    const double x = at[i];
    if (x <= t[0]) {
      out[i] = v[0];
      continue;
    }
    if (x >= t[n - 1]) {
      out[i] = v[n - 1];
      continue;
    }
    if (t[j] > x) j = 0;  // `at` not sorted: restart the walk
    while (j + 1 < n && t[j + 1] <= x) ++j;
    const double w = (x - t[j]) / (t[j + 1] - t[j]);
    out[i] = v[j] + w * (v[j + 1] - v[j]);
  }
  return out;
}

Eigen::VectorXd smooth_heading_between_steps(const Eigen::VectorXd& heading, const std::vector<std::uint8_t>& stance) {
  Eigen::VectorXd out = heading;
  std::vector<Eigen::Index> edges;
  for (std::size_t k = 1; k < stance.size(); ++k)
    if (stance[k] && !stance[k - 1]) edges.push_back(static_cast<Eigen::Index>(k));
  edges.push_back(heading.size());
  for (std::size_t e = 0; e + 1 < edges.size(); ++e) {
    const Eigen::Index a = edges[e], len = edges[e + 1] - a;
    if (len > 0) out.segment(a, len).setConstant(heading.segment(a, len).mean());
  }
  return out;
}

Eigen::VectorXd stride_moving_mean(const Eigen::VectorXd& heading, const std::vector<std::uint8_t>& stance) {
  const Eigen::Index n = heading.size();
  Eigen::VectorXd out = heading;
  std::vector<Eigen::Index> edges;
  for (std::size_t k = 1; k < stance.size(); ++k)
    if (stance[k] && !stance[k - 1]) edges.push_back(static_cast<Eigen::Index>(k));
  if (edges.size() < 2) return smooth_heading_between_steps(heading, stance);
  Eigen::VectorXd prefix(n + 1);
  prefix[0] = 0;
  for (Eigen::Index k = 0; k < n; ++k) prefix[k + 1] = prefix[k] + heading[k];
  std::size_t e = 0;
  for (Eigen::Index k = edges[0]; k < n; ++k) {
    while (e + 1 < edges.size() && edges[e + 1] <= k) ++e;
    // The stride containing k; after the last edge, the last full stride's length.
    const Eigen::Index len = e + 1 < edges.size() ? edges[e + 1] - edges[e] : edges[e] - edges[e - 1];
    const Eigen::Index a = std::max<Eigen::Index>(0, k - len / 2), b = std::min<Eigen::Index>(n, a + len);
    out[k] = (prefix[b] - prefix[a]) / static_cast<double>(b - a);
  }
  return out;
}

namespace {

Eigen::VectorXd unwrapped_yaw(const UnitRecording& u) {
  Eigen::VectorXd y(u.time.size());
  for (Eigen::Index k = 0; k < y.size(); ++k) y[k] = euler_zyx(u.orientation[static_cast<std::size_t>(k)]).yaw;
  return unwrap(y);
}

/// The other foot's stance on the distance foot's time base (nearest earlier sample).
std::vector<std::uint8_t> resample_flags(const Eigen::VectorXd& t, const std::vector<std::uint8_t>& f, const Eigen::VectorXd& at) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(at.size()));
  Eigen::Index j = 0;
  for (Eigen::Index i = 0; i < at.size(); ++i) {
    while (j + 1 < t.size() && t[j + 1] <= at[i]) ++j;
    out[static_cast<std::size_t>(i)] = f[static_cast<std::size_t>(j)];
  }
  return out;
}

}  // namespace

DeadReckoning dead_reckon(const Recording& recording, const DeadReckoningOptions& o) {
  o.Validate();
  DeadReckoning r;
  BodyUnit foot_id = BodyUnit::kRightFoot;
  if (o.distance_foot) foot_id = *o.distance_foot;
  else if (!recording.find(BodyUnit::kRightFoot)) foot_id = BodyUnit::kLeftFoot;
  const UnitRecording& foot = recording.at(foot_id);
  foot.Validate(to_string(foot_id));
  if (!foot.has_orientation())
    throw std::invalid_argument(std::string(to_string(foot_id)) + ": no orientation (estimate it with the AHRS filter first)");
  r.distance_unit = foot_id;
  r.time = foot.time;
  const Eigen::Index n = foot.time.size();
  r.stance = detect_stance(foot, o.stance);
  const BodyUnit other_id = foot_id == BodyUnit::kRightFoot ? BodyUnit::kLeftFoot : BodyUnit::kRightFoot;
  if (const UnitRecording* other = recording.find(other_id))
    r.stance_other = resample_flags(other->time, detect_stance(*other, o.stance), r.time);

  // Navigation-frame specific force of the foot, Eq. (5.1).
  Eigen::MatrixX3d f(n, 3);
  for (Eigen::Index k = 0; k < n; ++k)
    f.row(k) = rotate(foot.orientation[static_cast<std::size_t>(k)], foot.accel.row(k).transpose()).transpose();
  if (o.gravity) {
    r.gravity = *o.gravity;
  } else {
    Eigen::Index m = 0;
    while (m < n && r.stance[static_cast<std::size_t>(m)] && r.time[m] - r.time[0] <= o.gravity_window_s) ++m;
    r.gravity_estimated = m >= 10;
    r.gravity = r.gravity_estimated ? f.col(2).head(m).mean() : 9.81;
  }

  // ZUPT integration (trapezoidal): velocity reset to zero wherever I_step = 1.
  r.d = Eigen::VectorXd::Zero(n);
  r.dz = Eigen::VectorXd::Zero(n);
  Eigen::Vector3d v = Eigen::Vector3d::Zero(), a_prev = f.row(0).transpose() - Eigen::Vector3d(0, 0, r.gravity);
  for (Eigen::Index k = 1; k < n; ++k) {
    const double dt = r.time[k] - r.time[k - 1];
    const Eigen::Vector3d a = f.row(k).transpose() - Eigen::Vector3d(0, 0, r.gravity);
    Eigen::Vector3d v_new = v + 0.5 * dt * (a_prev + a);
    if (r.stance[static_cast<std::size_t>(k)]) v_new.setZero();
    const Eigen::Vector3d dp = 0.5 * dt * (v + v_new);
    r.d[k] = r.d[k - 1] + dp.head<2>().norm();
    r.dz[k] = r.dz[k - 1] + dp.z();
    v = v_new;
    a_prev = a;
  }

  // Heading ψ(k): chest yaw (or the foot's), on the foot's time base.
  const UnitRecording* head = &foot;
  if (o.heading == HeadingSource::kChest) {
    if (const UnitRecording* chest = recording.find(BodyUnit::kChest)) {
      chest->Validate("chest");
      if (!chest->has_orientation())
        throw std::invalid_argument("chest: no orientation (estimate it with the AHRS filter first)");
      head = chest;
    }
  }
  r.heading_unit = head->unit;
  r.heading_raw = head == &foot ? unwrapped_yaw(foot) : interpolate(head->time, unwrapped_yaw(*head), r.time);
  r.heading = !o.smooth_heading   ? r.heading_raw
              : o.heading_step_mean ? smooth_heading_between_steps(r.heading_raw, r.stance)
                                    : stride_moving_mean(r.heading_raw, r.stance);

  // u(k) and the path of Eq. (5.15).
  r.increments = Eigen::MatrixX3d::Zero(n, 3);
  r.path = Eigen::MatrixX3d::Zero(n, 3);
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    const double dd = r.d[k + 1] - r.d[k];
    r.increments.row(k) << dd * std::cos(r.heading[k]), dd * std::sin(r.heading[k]), r.dz[k + 1] - r.dz[k];
    r.path.row(k + 1) = r.path.row(k) + r.increments.row(k);
  }
  return r;
}

}  // namespace isense::pdr
