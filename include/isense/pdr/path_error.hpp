#pragma once
/// Errors of a reconstructed path against the truth (Sec. 5.4): Eq. (2.2) between the two
/// paths discretized at equal spacing, per metre of true path (cm/m, Tables 5.4–5.9), the
/// error at the position updates (Tables 5.6, 5.9), and, because a simulator knows the
/// position over time, the time-aligned RMS and final-position errors.
#include <Eigen/Core>
#include <vector>

#include "isense/pdr/recording.hpp"
#include "isense/pdr/smoother.hpp"

namespace isense::pdr {

/// Points every `spacing` metres along the polyline (first and last vertex included).
Eigen::MatrixX3d resample_by_length(const Eigen::MatrixX3d& path, double spacing);

struct PathErrorOptions {
  double spacing_m = 0.05;  ///< discretization of both paths (Sec. 5.4: "equally spaced points")
  int dimension = 2;        ///< 2: horizontal errors (2-D experiments); 3: with z
};

struct PathErrors {
  double path_length_m = 0;   ///< true path length
  double error_m = 0;         ///< E of Eq. (2.2)
  double error_cm_per_m = 0;  ///< 100 · E / path length
  double rms_m = 0;           ///< time-aligned RMS position error
  double final_m = 0;         ///< position error at the last sample
};

/// `time`/`estimate` are the reconstruction's samples; the truth is interpolated onto them
/// for the time-aligned errors. Throws std::invalid_argument on empty or mismatched input.
PathErrors path_errors(const Truth& truth, const Eigen::VectorXd& time, const Eigen::MatrixX3d& estimate,
                       const PathErrorOptions& options = {});

/// Tables 5.6 and 5.9: mean over the updates of |ξ̂_f(k₂|k₁) − p_true(k₂)| divided by the
/// true distance walked since the previous update (or the start), in cm/m; 0 without updates.
double update_error_cm_per_m(const Truth& truth, const Eigen::VectorXd& time, const std::vector<PositionUpdate>& updates,
                             int dimension = 2);

}  // namespace isense::pdr
