#include "isense/pdr/smoother.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "isense/core/error.hpp"
#include "isense/core/huge_page_allocator.hpp"

namespace isense::pdr {

void SmootherOptions::Validate() const {
  auto positive = [](double v, const char* f) {
    if (!std::isfinite(v) || !(v > 0)) throw core::OptionError(f, "must be finite and > 0");
  };
  positive(q_along, "q_along");
  positive(q_across, "q_across");
  positive(q_vertical, "q_vertical");
  positive(initial_variance, "initial_variance");
  if (!initial_position.allFinite()) throw core::OptionError("initial_position", "must be finite");
  if (!(max_update_distance > 0)) throw core::OptionError("max_update_distance", "must be > 0");
}

std::pair<Eigen::VectorXd, Eigen::MatrixXd> combine_estimates(const Eigen::VectorXd& x1, const Eigen::MatrixXd& s1,
                                                               const Eigen::VectorXd& x2, const Eigen::MatrixXd& s2) {
  const Eigen::MatrixXd i1 = s1.inverse(), i2 = s2.inverse();
  const Eigen::MatrixXd s = (i1 + i2).inverse();
  return {s * (i1 * x1 + i2 * x2), s};
}

namespace {

/// The rotation R_θ of Eq. (5.6) acting on the horizontal block.
Eigen::Matrix3d rot(double theta) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  const double c = std::cos(theta), s = std::sin(theta);
  r(0, 0) = c, r(0, 1) = -s, r(1, 0) = s, r(1, 1) = c;
  return r;
}

}  // namespace

SmootherResult smooth_path(const Eigen::MatrixX3d& u, const Eigen::VectorXd& psi, const std::vector<SwitchEvent>& switches,
                           const SwitchMap& map, const SmootherOptions& o) {
  o.Validate();
  map.Validate();
  const Eigen::Index n = u.rows();
  if (n < 1 || psi.size() != n) throw std::invalid_argument("smooth_path: increments and heading must have the same, non-zero length");
  if (!u.allFinite() || !psi.allFinite()) throw std::invalid_argument("smooth_path: non-finite increment or heading");
  const int dim = map.dimension;
  Eigen::Matrix3d q = Eigen::Matrix3d::Zero();
  q(0, 0) = o.q_along, q(1, 1) = o.q_across, q(2, 2) = dim == 3 ? o.q_vertical : 1.0;
  // 2-D runs carry z with a unit variance and zero increments, so the algebra stays 3×3.
  Eigen::MatrixX3d uu = u;
  if (dim == 2) uu.col(2).setZero();

  SmootherResult r;
  r.causal.resize(n, 3);
  r.smoothed.resize(n, 3);
  // Two 72-byte matrices per sample (an hour at 100 Hz: 52 MB): advised onto huge pages,
  // as 4 KiB first-touch faults would cost more than the filter.
  auto fresh = [n](std::vector<Eigen::Matrix3d>& v) {
    v.reserve(static_cast<std::size_t>(n));
    core::advise_huge_pages(v.data(), static_cast<std::size_t>(n) * sizeof(Eigen::Matrix3d));
    v.assign(static_cast<std::size_t>(n), Eigen::Matrix3d::Zero());
  };
  fresh(r.covariance);
  std::vector<Eigen::Matrix3d> sf;  // Σ_f(k|k₁)
  fresh(sf);
  Eigen::Matrix3d p0 = Eigen::Matrix3d::Identity() * o.initial_variance;
  if (dim == 2) p0(2, 2) = 1.0;
  r.causal.row(0) = o.initial_position.transpose();
  if (dim == 2) r.causal(0, 2) = 0.0;
  sf[0] = p0;

  std::size_t next = 0;
  Eigen::Index k1 = 0;
  auto finish_segment = [&](Eigen::Index a, Eigen::Index b) {  // no update at b: smoothed = forward
    for (Eigen::Index k = a; k <= b; ++k) {
      r.smoothed.row(k) = r.causal.row(k);
      r.covariance[static_cast<std::size_t>(k)] = sf[static_cast<std::size_t>(k)];
    }
  };
  for (Eigen::Index k = 1; k < n; ++k) {
    // Forward prediction, Eqs. (5.7)–(5.8).
    const Eigen::Matrix3d rd = rot(psi[k] - psi[k - 1]), rp = rot(psi[k]);
    r.causal.row(k) = r.causal.row(k - 1) + uu.row(k - 1);
    sf[static_cast<std::size_t>(k)] = rd * sf[static_cast<std::size_t>(k - 1)] * rd.transpose() + rp * q * rp.transpose();
    while (next < switches.size() && static_cast<Eigen::Index>(switches[next].index) < k) ++next;
    if (next >= switches.size() || static_cast<Eigen::Index>(switches[next].index) != k) continue;
    const SwitchEvent& ev = switches[next++];
    const Eigen::Vector3d xf = r.causal.row(k).transpose();
    const auto loc = map.nearest(ev.type, xf);  // Eqs. (5.11)–(5.12)
    double gap = 0;
    if (loc)
      for (int c = 0; c < dim; ++c) gap += (map.locations[*loc].mean[c] - xf[c]) * (map.locations[*loc].mean[c] - xf[c]);
    if (!loc || std::sqrt(gap) > o.max_update_distance) {
      ++r.skipped;
      continue;
    }
    const SwitchLocation& l = map.locations[*loc];
    r.updates.push_back({static_cast<std::size_t>(k), ev.type, *loc, xf, l.mean});
    Eigen::Vector3d mu = l.mean;
    Eigen::Matrix3d pl = l.covariance;
    if (dim == 2) {
      mu.z() = 0;
      pl.row(2).setZero(), pl.col(2).setZero(), pl(2, 2) = 1.0;
    }
    // Backward pass from k₂ = k to k₁ (Eqs. 5.9–5.10) and the combination (5.13)–(5.14).
    Eigen::Vector3d xb = mu;
    Eigen::Matrix3d sb = pl;
    r.smoothed.row(k) = mu.transpose();
    r.covariance[static_cast<std::size_t>(k)] = pl;
    for (Eigen::Index j = k; j > k1 + 1; --j) {
      xb -= uu.row(j - 1).transpose();
      const Eigen::Matrix3d rb = rot(psi[j - 1] - psi[j]), rq = rot(psi[j - 1]);
      sb = rb * sb * rb.transpose() + rq * q * rq.transpose();
      const Eigen::Matrix3d& s_f = sf[static_cast<std::size_t>(j - 1)];
      const Eigen::Matrix3d i_f = s_f.inverse(), i_b = sb.inverse();
      const Eigen::Matrix3d s = (i_f + i_b).inverse();
      r.smoothed.row(j - 1) = (s * (i_f * r.causal.row(j - 1).transpose() + i_b * xb)).transpose();
      r.covariance[static_cast<std::size_t>(j - 1)] = s;
    }
    if (k1 == 0 && r.updates.size() == 1) {  // the start has no earlier update: it is smoothed too
      r.covariance[0] = sf[0];
      if (k > 1) {
        // sample 0 itself: combine the initial condition with the backward estimate
        Eigen::Vector3d x0 = xb - uu.row(0).transpose();
        const Eigen::Matrix3d rb = rot(psi[0] - psi[1]), rq = rot(psi[0]);
        const Eigen::Matrix3d sb0 = rb * sb * rb.transpose() + rq * q * rq.transpose();
        const auto [x, s] = combine_estimates(r.causal.row(0).transpose(), sf[0], x0, sb0);
        r.smoothed.row(0) = x.transpose();
        r.covariance[0] = s;
      } else {
        r.smoothed.row(0) = r.causal.row(0);
      }
    } else {
      r.smoothed.row(k1) = r.causal.row(k1);  // the previous update's location
      r.covariance[static_cast<std::size_t>(k1)] = sf[static_cast<std::size_t>(k1)];
    }
    // Restart the forward filter at the location (ξ̂_f(k₂|k₂) = μ, Σ_f(k₂|k₂) = P).
    r.causal.row(k) = mu.transpose();
    sf[static_cast<std::size_t>(k)] = pl;
    k1 = k;
  }
  if (r.updates.empty()) finish_segment(0, n - 1);
  else finish_segment(k1, n - 1);
  return r;
}

}  // namespace isense::pdr
