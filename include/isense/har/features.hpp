#pragma once
/// The 1,170 features of thesis Sec. 4.3 (Eq. 4.1) and their normalization.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "isense/har/dataset.hpp"

namespace isense::har {

inline constexpr int kFeaturesPerChannel = 26;  ///< 5 stats + 5 peaks + 5 freqs + 11 acf
inline constexpr int kNumFeatures = 1170;

/// Feature layout (documented in docs/har.md): blocks of 45 channels each, in this
/// order: min, max, mean, skewness, kurtosis (225); dft-peak-1..5 (225);
/// dft-freq-1..5 (225); acf-0, acf-5, ..., acf-50 (495). Names like "LL.x-acc.mean",
/// "RL.y-mag.dft-peak-5", "T.z-gyro.acf-10".
std::vector<std::string> feature_names();

/// Features of one segment (rows = samples, 45 columns). Throws on wrong shape.
Eigen::VectorXd extract_features(const Segment& segment);

/// N × 1170 feature matrix, one row a segment, computed on `threads` workers.
Eigen::MatrixXd extract_features(const Dataset& data, unsigned threads = 0);

/// Min–max normalization to [0, 1] per column (Sec. 4.3); constant columns map to 0.
/// Values outside the fitted range (test data) fall outside [0,1]: no clipping.
/// fit_zscore() reuses the same affine map x ↦ (x − min) / range with min = the column
/// mean and range = its (population) standard deviation: per-column standardization.
struct MinMaxScaler {
  Eigen::RowVectorXd min, range;
  void fit(const Eigen::MatrixXd& X);
  void fit_zscore(const Eigen::MatrixXd& X);
  Eigen::MatrixXd transform(const Eigen::MatrixXd& X) const;
};

}  // namespace isense::har
