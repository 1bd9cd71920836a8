#pragma once
/// Simultaneous localization and activity recognition, Sec. 5.3.3: the forward predictor
/// with heading-rotated process noise (Eqs. 5.5–5.8), a position update at each activity
/// switch onto the nearest map location of its type (Eqs. 5.11–5.12), the backward pass to
/// the previous update (Eqs. 5.9–5.10) and their minimum-covariance combination
/// (Eqs. 5.13–5.14, Appendix B). 2-D or 3-D (the map's dimension).
#include <Eigen/Core>
#include <vector>

#include "isense/pdr/activity.hpp"
#include "isense/pdr/switch_map.hpp"

namespace isense::pdr {

struct SmootherOptions {
  /// Q of Eq. (5.5) per sample: along the heading, across it (Table 5.3: diag(0.01, 0.1) m²),
  /// and vertical (3-D only; not in the thesis, as the along-heading term).
  double q_along = 0.01, q_across = 0.1, q_vertical = 0.01;
  double initial_variance = 0.01;  ///< P_ξ(0) = 0.01 I (Table 5.3)
  Eigen::Vector3d initial_position = Eigen::Vector3d::Zero();  ///< μ_ξ(0)
  /// Skip an update whose nearest location is farther than this from the forward estimate
  /// (m; infinity = always update, as the thesis did).
  double max_update_distance = std::numeric_limits<double>::infinity();
  void Validate() const;
};

struct PositionUpdate {
  std::size_t index = 0;         ///< sample k₂ of the switch
  SwitchType type = SwitchType::kWS;
  std::size_t location = 0;      ///< index into the map's locations (i* or j*)
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();  ///< ξ̂_f(k₂|k₁) just before the update
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();     ///< the location's mean
};

struct SmootherResult {
  Eigen::MatrixX3d causal;    ///< online output: ξ̂_f(k|k₁), reset at each update
  Eigen::MatrixX3d smoothed;  ///< Eq. (5.13) between updates, ξ̂_f after the last one
  std::vector<Eigen::Matrix3d> covariance;  ///< of `smoothed` (Eq. 5.14), per sample
  std::vector<PositionUpdate> updates;
  std::size_t skipped = 0;    ///< switches without a location of their type (or too far)
};

/// increments: u(k) rows (sample k → k+1), heading ψ(k) (rad), both of one time base;
/// switches index that base. Throws std::invalid_argument on mismatched sizes, a switch
/// index out of range or an invalid map.
SmootherResult smooth_path(const Eigen::MatrixX3d& increments, const Eigen::VectorXd& heading,
                           const std::vector<SwitchEvent>& switches, const SwitchMap& map,
                           const SmootherOptions& options = {});

/// Eqs. (B.10)–(B.11): the minimum-covariance unbiased combination of two uncorrelated
/// estimates; returns (x, Σ).
std::pair<Eigen::VectorXd, Eigen::MatrixXd> combine_estimates(const Eigen::VectorXd& x1, const Eigen::MatrixXd& s1,
                                                               const Eigen::VectorXd& x2, const Eigen::MatrixXd& s2);

}  // namespace isense::pdr
