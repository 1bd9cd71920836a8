#pragma once
/// Walking-versus-stairs recognition for the 3-D experiments (Sec. 5.4.1): the har
/// module's k-NN on the running mean and variance of the two leg units' accelerometer
/// and gyroscope over 5-s windows, trained on the Daily and Sports Activities data
/// (A9 + A10 walking, A5 + A6 stairs; right and left leg units; no magnetometers) or on
/// labelled windows of simulated walks.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "isense/har/dataset.hpp"
#include "isense/har/knn.hpp"
#include "isense/pdr/recording.hpp"

namespace isense::pdr {

/// How the recording's knee units sit relative to the Daily and Sports Activities leg
/// units (x down the leg, z out of the leg's side, y completing the frame; measured on
/// the data: standing reads f_x ≈ −9.8 m/s², knee flexion turns about z).
enum class KneeMounting {
  kDsa,           ///< the recording already uses that mounting
  kAlignedReset,  ///< the unit's frame was reset to the navigation frame at rest (x forward, z up), as isense's simulator does
};

struct StairsOptions {
  double window_s = 5.0;   ///< running mean and variance window (Sec. 5.4.1: as the training segments)
  int k = 7;               ///< neighbours (Sec. 4.4.2.4)
  double hop_s = 0.2;      ///< a window is classified every hop_s; samples in between take its label
  KneeMounting mounting = KneeMounting::kAlignedReset;
  void Validate() const;
};

/// Features of one window: for the right then the left knee, the mean and the variance of
/// each accelerometer and gyroscope axis (24 values), in the DSA mounting.
class StairsClassifier {
 public:
  explicit StairsClassifier(const StairsOptions& options = {});
  /// Trains on the data set's A5, A6 (stairs) and A9, A10 (walking) segments of the given
  /// subjects (empty = all); the segments' own 5-s windows give the features. Throws
  /// std::invalid_argument if neither class has segments.
  void train_dsa(const har::Dataset& data, const std::vector<int>& subjects = {});
  /// Trains on windows cut from recordings with known activity (per sample of each
  /// recording's right-knee time base; stairs vs everything else).
  void train_recordings(const std::vector<const Recording*>& recordings, const std::vector<std::vector<Activity>>& labels);
  bool trained() const { return trained_; }
  /// 1 where the window centred on each sample of `time` is classified as stairs. Needs
  /// both knee units. Throws std::logic_error if untrained.
  std::vector<std::uint8_t> classify(const Recording& recording, const Eigen::VectorXd& time) const;
  /// The 24 features of windows centred on `centres` (s) of a recording.
  Eigen::MatrixXd window_features(const Recording& recording, const Eigen::VectorXd& centres) const;
  std::size_t training_size() const { return static_cast<std::size_t>(train_x_.rows()); }

 private:
  StairsOptions options_;
  har::Knn knn_;
  Eigen::MatrixXd train_x_;
  bool trained_ = false;
};

/// Stairs from the foot's own ZUPT height (beyond the thesis): 1 where d_z changes by more
/// than min_rate · window over the window centred on the sample. A stair rise of 0.17 m
/// per step at 1.6 steps/s climbs 0.27 m/s; ZUPT keeps level walking's height drift to
/// millimetres per step, so 0.1 m/s separates them with a wide margin.
std::vector<std::uint8_t> stairs_from_height(const Eigen::VectorXd& time, const Eigen::VectorXd& dz, double window_s = 2.0,
                                             double min_rate_m_per_s = 0.1);

}  // namespace isense::pdr
