#include "isense/har/features.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "har/feature_matrix.hpp"
#include "har/spectrum.hpp"
#include "isense/core/error.hpp"

namespace isense::har {
namespace {

constexpr int kN = kSamplesPerSegment;
constexpr int kC = kNumChannels;
constexpr int kNumPeaks = 5;             // "the maximum five Fourier peaks" (Sec. 4.3)
constexpr int kNumLags = 11;             // R(0), R(5), ..., R(50) (Sec. 4.3)
constexpr int kLagStep = 5;
constexpr int kLastBin = kN / 2;         // 62: one-sided spectrum, DC (bin 0) excluded
constexpr double kBinHz = kSampleRateHz / kN;  // 0.2 Hz per DFT bin
/// A spectral value at most this fraction of sum|s_i - mu| (an upper bound of every
/// |S_DFT(k)|, k >= 1) is rounding noise, not a peak (docs/har.md, "DFT peaks").
constexpr double kPeakNoiseFloor = 1e-9;

// Feature blocks of kC values each, in the order of Sec. 4.3 (see features.hpp).
constexpr int kMinBlock = 0, kMaxBlock = 1, kMeanBlock = 2, kSkewBlock = 3, kKurtBlock = 4;
constexpr int kPeakBlock = 5, kFreqBlock = kPeakBlock + kNumPeaks, kAcfBlock = kFreqBlock + kNumPeaks;
static_assert(kAcfBlock + kNumLags == kFeaturesPerChannel);
static_assert(kFeaturesPerChannel * kC == kNumFeatures);

std::string block_name(int b) {
  static const std::array<const char*, 5> stats = {"min", "max", "mean", "skewness", "kurtosis"};
  if (b < kPeakBlock) return stats[static_cast<std::size_t>(b)];
  if (b < kFreqBlock) return "dft-peak-" + std::to_string(b - kPeakBlock + 1);
  if (b < kAcfBlock) return "dft-freq-" + std::to_string(b - kFreqBlock + 1);
  return "acf-" + std::to_string((b - kAcfBlock) * kLagStep);
}

/// Eq. 4.1 time-domain features of one channel; writes the centred signal to `d` and
/// returns sum |s_i - mu| (for the spectral noise floor).
double time_features(const double* s, double* d, int c, double* f) {
  double mn = s[0], mx = s[0], sum = 0.0;
  for (int i = 0; i < kN; ++i) {
    mn = std::min(mn, s[i]);
    mx = std::max(mx, s[i]);
    sum += s[i];
  }
  // A constant channel has mean exactly its value, so every deviation is exactly 0.
  // (A NaN escapes min/max but not the sum, so the mean stays NaN for the caller's check.)
  const double mu = mn == mx && std::isfinite(sum) ? mn : sum / kN;
  double m2 = 0.0, m3 = 0.0, m4 = 0.0, abs_sum = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double e = s[i] - mu, e2 = e * e;
    d[i] = e;
    abs_sum += std::abs(e);
    m2 += e2;
    m3 += e2 * e;
    m4 += e2 * e2;
  }
  m2 /= kN;
  m3 /= kN;
  m4 /= kN;
  const bool constant = m2 <= 0.0;  // sigma = 0: skewness and kurtosis defined as 0
  f[kMinBlock * kC + c] = mn;
  f[kMaxBlock * kC + c] = mx;
  f[kMeanBlock * kC + c] = mu;
  f[kSkewBlock * kC + c] = constant ? 0.0 : m3 / (m2 * std::sqrt(m2));
  f[kKurtBlock * kC + c] = constant ? 0.0 : m4 / (m2 * m2);  // not excess kurtosis
  return abs_sum;
}

/// Unbiased autocorrelation R(lag) = 1/(N - lag) sum_{i<N-lag} d_i d_{i+lag} (Eq. 4.1).
void autocorrelation(const double* d, int c, double* f) {
  for (int j = 0; j < kNumLags; ++j) {
    const int lag = j * kLagStep, n = kN - lag;
    double acc[4] = {0.0, 0.0, 0.0, 0.0};  // independent sums hide the add latency
    int i = 0;
    for (; i + 4 <= n; i += 4)
      for (int u = 0; u < 4; ++u) acc[u] += d[i + u] * d[i + u + lag];
    for (; i < n; ++i) acc[0] += d[i] * d[i + lag];
    f[(kAcfBlock + j) * kC + c] = ((acc[0] + acc[1]) + (acc[2] + acc[3])) / n;
  }
}

/// The five largest local maxima of |S_DFT(k)| over k = 1..62 (docs/har.md).
void dft_peaks(const double* power, double abs_sum, int c, double* f) {
  const double floor = kPeakNoiseFloor * abs_sum;
  const double floor2 = floor * floor;
  std::array<std::pair<double, int>, kLastBin> peaks;  // (power, bin)
  int count = 0;
  for (int k = 1; k <= kLastBin; ++k) {
    const double left = k > 1 ? power[k - 1] : -1.0;
    const double right = k < kLastBin ? power[k + 1] : -1.0;
    // ">" on the left, ">=" on the right: a plateau counts once, at its lowest bin.
    if (power[k] > floor2 && power[k] > left && power[k] >= right)
      peaks[static_cast<std::size_t>(count++)] = {power[k], k};
  }
  const int kept = std::min(count, kNumPeaks);
  std::partial_sort(peaks.begin(), peaks.begin() + kept, peaks.begin() + count,
                    [](const auto& a, const auto& b) {
                      return a.first > b.first || (a.first == b.first && a.second < b.second);
                    });
  for (int j = 0; j < kNumPeaks; ++j) {  // missing peaks: magnitude 0 at 0 Hz
    const bool have = j < kept;
    f[(kPeakBlock + j) * kC + c] = have ? std::sqrt(peaks[static_cast<std::size_t>(j)].first) : 0.0;
    f[(kFreqBlock + j) * kC + c] = have ? peaks[static_cast<std::size_t>(j)].second * kBinHz : 0.0;
  }
}

void check_shape(const Segment& segment, const std::string& where) {
  if (segment.rows() != kN || segment.cols() != kC)
    throw std::invalid_argument((where.empty() ? "" : where + ": ") + "segment must be " +
                                std::to_string(kN) + " x " + std::to_string(kC) + ", got " +
                                std::to_string(segment.rows()) + " x " + std::to_string(segment.cols()));
}

/// Throws naming the first non-finite value (row = line, channel = field).
void check_finite(const Segment& segment, const std::string& where) {
  for (Eigen::Index c = 0; c < segment.cols(); ++c)
    for (Eigen::Index r = 0; r < segment.rows(); ++r)
      if (!std::isfinite(segment(r, c)))
        throw core::InputError(where.empty() ? "segment" : where, static_cast<std::size_t>(r + 1),
                               channel_name(static_cast<int>(c)), "non-finite value");
  throw core::InputError(where.empty() ? "segment" : where, 0, "", "values too large: the features overflow");
}

/// All 1,170 features of a 125 x 45 segment into f[0..1170). Returns false when a value
/// is not finite (a non-finite value makes its channel's sum non-finite), saving a
/// separate pass over the data.
bool extract_into(const Segment& segment, double* f) {
  detail::SpectrumWorkspace& ws = detail::thread_spectrum_workspace();
  std::array<double, kC> abs_sum;
  for (int c = 0; c < kC; ++c) {
    double* d = ws.input() + c * kN;
    abs_sum[static_cast<std::size_t>(c)] = time_features(segment.col(c).data(), d, c, f);
    autocorrelation(d, c, f);
  }
  ws.compute();  // the DFT of the centred signal: same S_DFT(k) for k >= 1
  for (int c = 0; c < kC; ++c) dft_peaks(ws.power(c), abs_sum[static_cast<std::size_t>(c)], c, f);
  for (int c = 0; c < kC; ++c)
    if (!std::isfinite(f[kMeanBlock * kC + c])) return false;
  return true;
}

}  // namespace

std::vector<std::string> feature_names() {
  std::vector<std::string> names;
  names.reserve(kNumFeatures);
  for (int b = 0; b < kFeaturesPerChannel; ++b)
    for (int c = 0; c < kC; ++c) names.push_back(channel_name(c) + "." + block_name(b));
  return names;
}

Eigen::VectorXd extract_features(const Segment& segment) {
  check_shape(segment, "");
  Eigen::VectorXd f(kNumFeatures);
  if (!extract_into(segment, f.data())) check_finite(segment, "");
  return f;
}

Eigen::MatrixXd extract_features(const Dataset& data, unsigned threads) {
  return detail::feature_matrix(data.size(), kNumFeatures, threads, [&](std::size_t i, double* row) {
    auto where = [&] { return i < data.source.size() ? data.source[i] : "segment " + std::to_string(i); };
    check_shape(data.signals[i], data.signals[i].rows() == kN && data.signals[i].cols() == kC ? "" : where());
    if (!extract_into(data.signals[i], row)) check_finite(data.signals[i], where());
  });
}

void MinMaxScaler::fit(const Eigen::MatrixXd& X) {
  if (X.rows() == 0 || X.cols() == 0) throw std::invalid_argument("MinMaxScaler::fit: empty matrix");
  if (!X.allFinite()) throw std::invalid_argument("MinMaxScaler::fit: non-finite value in X");
  min = X.colwise().minCoeff();
  range = X.colwise().maxCoeff() - min;
}

void MinMaxScaler::fit_zscore(const Eigen::MatrixXd& X) {
  if (X.rows() == 0 || X.cols() == 0) throw std::invalid_argument("MinMaxScaler::fit_zscore: empty matrix");
  if (!X.allFinite()) throw std::invalid_argument("MinMaxScaler::fit_zscore: non-finite value in X");
  min = X.colwise().mean();
  range = ((X.rowwise() - min).array().square().colwise().sum() / static_cast<double>(X.rows())).sqrt();
  // A spread at rounding level is a constant column: map it to 0 as fit() does.
  for (Eigen::Index j = 0; j < range.size(); ++j)
    if (range(j) <= 1e-12 * std::max(1.0, std::abs(min(j)))) range(j) = 0.0;
}

Eigen::MatrixXd MinMaxScaler::transform(const Eigen::MatrixXd& X) const {
  if (min.size() == 0) throw std::invalid_argument("MinMaxScaler::transform: fit() has not been called");
  if (X.cols() != min.size())
    throw std::invalid_argument("MinMaxScaler::transform: X has " + std::to_string(X.cols()) +
                                " columns, the scaler was fitted on " + std::to_string(min.size()));
  Eigen::MatrixXd out(X.rows(), X.cols());
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    if (range(j) > 0.0)
      out.col(j) = (X.col(j).array() - min(j)) / range(j);
    else
      out.col(j).setZero();  // constant in the training data
  }
  return out;
}

}  // namespace isense::har
