#include "isense/pdr/stairs.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "isense/core/error.hpp"

namespace isense::pdr {

void StairsOptions::Validate() const {
  if (!std::isfinite(window_s) || !(window_s > 0)) throw core::OptionError("window_s", "must be > 0");
  if (k < 1) throw core::OptionError("k", "must be >= 1");
  if (!std::isfinite(hop_s) || !(hop_s > 0)) throw core::OptionError("hop_s", "must be > 0");
}

namespace {

har::ClassifierOptions knn_options(int k) {
  har::ClassifierOptions o;
  o.knn_k = k;
  return o;
}

/// Sensor-frame vectors of a reset-aligned knee (x forward, y left, z up at rest) in the
/// DSA leg mounting: x down, z out of the leg's outer side, y = z × x.
Eigen::Matrix3d dsa_from_aligned(BodyUnit knee) {
  Eigen::Matrix3d c;
  if (knee == BodyUnit::kRightKnee) c << 0, 0, -1, 1, 0, 0, 0, -1, 0;   // z to the right
  else c << 0, 0, -1, -1, 0, 0, 0, 1, 0;                               // z to the left
  return c;
}

/// Mean and variance of the 6 channels over rows [a, b] of one knee.
void add_stats(const UnitRecording& u, Eigen::Index a, Eigen::Index b, const Eigen::Matrix3d& c, double* out) {
  const Eigen::Index n = b - a + 1;
  for (int block = 0; block < 2; ++block) {
    const Eigen::MatrixX3d x = (block == 0 ? u.accel : u.gyro).middleRows(a, n) * c.transpose();
    const Eigen::RowVector3d mean = x.colwise().mean();
    const Eigen::RowVector3d var = (x.rowwise() - mean).array().square().colwise().sum() / static_cast<double>(std::max<Eigen::Index>(1, n - 1));
    for (int i = 0; i < 3; ++i) {
      out[block * 6 + i] = mean[i];
      out[block * 6 + 3 + i] = var[i];
    }
  }
}

}  // namespace

StairsClassifier::StairsClassifier(const StairsOptions& options) : options_(options), knn_(knn_options(options.k)) {
  options_.Validate();
}

void StairsClassifier::train_dsa(const har::Dataset& data, const std::vector<int>& subjects) {
  // A5, A6 stairs; A9, A10 walking (0-based 4, 5, 8, 9). Leg units RL (channels 27..35)
  // and LL (36..44): accelerometer and gyroscope, no magnetometer.
  std::vector<Eigen::VectorXd> rows;
  std::vector<int> labels;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const int a = data.activity[i];
    const bool stairs = a == 4 || a == 5, walking = a == 8 || a == 9;
    if (!stairs && !walking) continue;
    if (!subjects.empty() && std::find(subjects.begin(), subjects.end(), data.subject[i]) == subjects.end()) continue;
    const har::Segment& s = data.signals[i];
    Eigen::VectorXd f(24);
    for (int unit = 0; unit < 2; ++unit) {
      const int c0 = unit == 0 ? 27 : 36;
      for (int block = 0; block < 2; ++block) {
        const Eigen::MatrixXd x = s.middleCols(c0 + 3 * block, 3);
        const Eigen::RowVectorXd mean = x.colwise().mean();
        const Eigen::RowVectorXd var = (x.rowwise() - mean).array().square().colwise().sum() / static_cast<double>(x.rows() - 1);
        for (int j = 0; j < 3; ++j) {
          f[unit * 12 + block * 6 + j] = mean[j];
          f[unit * 12 + block * 6 + 3 + j] = var[j];
        }
      }
    }
    rows.push_back(f);
    labels.push_back(stairs ? 1 : 0);
  }
  if (std::count(labels.begin(), labels.end(), 1) == 0 || std::count(labels.begin(), labels.end(), 0) == 0)
    throw std::invalid_argument("StairsClassifier::train_dsa: the data set needs walking (A9, A10) and stairs (A5, A6) segments");
  train_x_.resize(static_cast<Eigen::Index>(rows.size()), 24);
  Eigen::VectorXi y(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    train_x_.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
    y[static_cast<Eigen::Index>(i)] = labels[i];
  }
  knn_.fit(train_x_, y, 2);
  trained_ = true;
}

Eigen::MatrixXd StairsClassifier::window_features(const Recording& recording, const Eigen::VectorXd& centres) const {
  const UnitRecording& r = recording.at(BodyUnit::kRightKnee);
  const UnitRecording& l = recording.at(BodyUnit::kLeftKnee);
  const Eigen::Matrix3d cr = options_.mounting == KneeMounting::kDsa ? Eigen::Matrix3d::Identity() : dsa_from_aligned(BodyUnit::kRightKnee);
  const Eigen::Matrix3d cl = options_.mounting == KneeMounting::kDsa ? Eigen::Matrix3d::Identity() : dsa_from_aligned(BodyUnit::kLeftKnee);
  Eigen::MatrixXd f(centres.size(), 24);
  const double h = 0.5 * options_.window_s;
  auto range = [&](const UnitRecording& u, double c, Eigen::Index& a, Eigen::Index& b) {
    const double* t = u.time.data();
    a = std::lower_bound(t, t + u.time.size(), c - h) - t;
    b = std::upper_bound(t, t + u.time.size(), c + h) - t - 1;
    a = std::min<Eigen::Index>(a, u.time.size() - 1);
    b = std::max(a, b);
  };
  for (Eigen::Index i = 0; i < centres.size(); ++i) {
    Eigen::Index a = 0, b = 0;
    double row[24];
    range(r, centres[i], a, b);
    add_stats(r, a, b, cr, row);
    range(l, centres[i], a, b);
    add_stats(l, a, b, cl, row + 12);
    f.row(i) = Eigen::Map<Eigen::RowVectorXd>(row, 24);
  }
  return f;
}

void StairsClassifier::train_recordings(const std::vector<const Recording*>& recordings,
                                        const std::vector<std::vector<Activity>>& labels) {
  if (recordings.size() != labels.size()) throw std::invalid_argument("train_recordings: one label vector per recording");
  std::vector<Eigen::MatrixXd> xs;
  std::vector<int> ys;
  for (std::size_t i = 0; i < recordings.size(); ++i) {
    const UnitRecording& knee = recordings[i]->at(BodyUnit::kRightKnee);
    if (labels[i].size() != knee.size()) throw std::invalid_argument("train_recordings: labels must follow the right knee's samples");
    // Non-overlapping 5-s windows, labelled by their centre sample, like the data set's segments.
    std::vector<double> centres;
    std::vector<int> y;
    for (double c = knee.time[0] + 0.5 * options_.window_s; c + 0.5 * options_.window_s <= knee.time[knee.time.size() - 1];
         c += options_.window_s) {
      const auto k = std::lower_bound(knee.time.data(), knee.time.data() + knee.time.size(), c) - knee.time.data();
      centres.push_back(c);
      y.push_back(labels[i][static_cast<std::size_t>(k)] == Activity::kStairs ? 1 : 0);
    }
    xs.push_back(window_features(*recordings[i], Eigen::Map<const Eigen::VectorXd>(centres.data(), static_cast<Eigen::Index>(centres.size()))));
    ys.insert(ys.end(), y.begin(), y.end());
  }
  Eigen::Index n = 0;
  for (const auto& x : xs) n += x.rows();
  if (std::count(ys.begin(), ys.end(), 1) == 0 || std::count(ys.begin(), ys.end(), 0) == 0)
    throw std::invalid_argument("train_recordings: needs windows of both stairs and other activities");
  train_x_.resize(n, 24);
  Eigen::Index at = 0;
  for (const auto& x : xs) train_x_.middleRows(at, x.rows()) = x, at += x.rows();
  knn_.fit(train_x_, Eigen::Map<const Eigen::VectorXi>(ys.data(), static_cast<Eigen::Index>(ys.size())), 2);
  trained_ = true;
}

std::vector<std::uint8_t> StairsClassifier::classify(const Recording& recording, const Eigen::VectorXd& time) const {
  if (!trained_) throw std::logic_error("StairsClassifier::classify: not trained");
  std::vector<std::uint8_t> out(static_cast<std::size_t>(time.size()), 0);
  if (time.size() == 0) return out;
  std::vector<double> centres;
  for (double c = time[0]; c <= time[time.size() - 1] + 1e-12; c += options_.hop_s) centres.push_back(c);
  const Eigen::VectorXi label = knn_.predict(window_features(recording, Eigen::Map<const Eigen::VectorXd>(centres.data(), static_cast<Eigen::Index>(centres.size()))));
  for (Eigen::Index i = 0; i < time.size(); ++i) {
    const auto j = static_cast<Eigen::Index>(std::lround((time[i] - time[0]) / options_.hop_s));
    out[static_cast<std::size_t>(i)] = label[std::min<Eigen::Index>(j, label.size() - 1)] == 1;
  }
  return out;
}

std::vector<std::uint8_t> stairs_from_height(const Eigen::VectorXd& time, const Eigen::VectorXd& dz, double window_s,
                                             double min_rate_m_per_s) {
  if (time.size() != dz.size()) throw std::invalid_argument("stairs_from_height: time and dz differ in length");
  if (!(window_s > 0) || !(min_rate_m_per_s > 0)) throw core::OptionError("stairs_from_height", "window and rate must be > 0");
  const Eigen::Index n = time.size();
  std::vector<std::uint8_t> out(static_cast<std::size_t>(n), 0);
  const double* t = time.data();
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index a = std::lower_bound(t, t + n, t[k] - 0.5 * window_s) - t;
    const Eigen::Index b = std::min<Eigen::Index>(n - 1, std::lower_bound(t, t + n, t[k] + 0.5 * window_s) - t);
    out[static_cast<std::size_t>(k)] = std::abs(dz[b] - dz[a]) > min_rate_m_per_s * window_s;
  }
  return out;
}

}  // namespace isense::pdr
