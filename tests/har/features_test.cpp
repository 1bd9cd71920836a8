// Features of Sec. 4.3 / Eq. 4.1 on signals with hand-computed answers, against a naive
// DFT, on the real embedded subset; and the min-max scaler.
#include "isense/har/features.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <set>

#include "isense/core/error.hpp"

namespace isense::har {
namespace {

constexpr int kN = kSamplesPerSegment;
constexpr int kC = kNumChannels;
constexpr double kExactTol = 1e-12;     // sums of a few hundred O(1) terms
constexpr double kSpectrumTol = 1e-9;   // relative: FFT vs closed form / naive DFT
constexpr double kBinHz = kSampleRateHz / kN;

// Block indices of the layout in features.hpp.
enum Block { kMin = 0, kMax, kMean, kSkew, kKurt, kPeak1, kFreq1 = kPeak1 + 5, kAcf0 = kFreq1 + 5 };

double feature(const Eigen::VectorXd& f, int block, int channel) { return f(block * kC + channel); }

/// A segment whose every channel is `signal` (one value per sample).
Segment all_channels(const std::function<double(int)>& signal) {
  Segment s(kN, kC);
  for (int i = 0; i < kN; ++i) s.row(i).setConstant(signal(i));
  return s;
}

double cosine(double amplitude, int bin, int i) {
  return amplitude * std::cos(2.0 * std::numbers::pi * bin * i / kN);
}

TEST(FeatureNames, CountOrderAndExamples) {
  const std::vector<std::string> names = feature_names();
  ASSERT_EQ(names.size(), static_cast<std::size_t>(kNumFeatures));
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  EXPECT_EQ(names[0], "T.x-acc.min");
  EXPECT_EQ(names[kMean * kC + 36], "LL.x-acc.mean");
  EXPECT_EQ(names[(kPeak1 + 4) * kC + 34], "RL.y-mag.dft-peak-5");
  EXPECT_EQ(names[kFreq1 * kC + 5], "T.z-gyro.dft-freq-1");
  EXPECT_EQ(names[(kAcf0 + 2) * kC + 12], "RA.x-gyro.acf-10");
  EXPECT_EQ(names[kKurt * kC + 44], "LL.z-mag.kurtosis");
  EXPECT_EQ(names.back(), "LL.z-mag.acf-50");
}

TEST(ExtractFeatures, ConstantSignalHasZeroShapeAndSpectrum) {
  const Eigen::VectorXd f = extract_features(all_channels([](int) { return 0.1; }));
  ASSERT_EQ(f.size(), kNumFeatures);
  ASSERT_TRUE(f.allFinite());
  for (int c = 0; c < kC; ++c) {
    EXPECT_EQ(feature(f, kMin, c), 0.1);
    EXPECT_EQ(feature(f, kMax, c), 0.1);
    EXPECT_EQ(feature(f, kMean, c), 0.1);  // exactly, not sum/N with rounding
    EXPECT_EQ(feature(f, kSkew, c), 0.0);  // sigma = 0: defined as 0
    EXPECT_EQ(feature(f, kKurt, c), 0.0);
    for (int j = 0; j < 5; ++j) {
      EXPECT_EQ(feature(f, kPeak1 + j, c), 0.0);
      EXPECT_EQ(feature(f, kFreq1 + j, c), 0.0);
    }
    for (int j = 0; j < 11; ++j) EXPECT_EQ(feature(f, kAcf0 + j, c), 0.0);
  }
}

TEST(ExtractFeatures, RampMomentsAndAutocorrelation) {
  const Eigen::VectorXd f = extract_features(all_channels([](int i) { return static_cast<double>(i); }));
  const double n2 = static_cast<double>(kN) * kN;
  EXPECT_EQ(feature(f, kMin, 7), 0.0);
  EXPECT_EQ(feature(f, kMax, 7), kN - 1.0);
  EXPECT_NEAR(feature(f, kMean, 7), 62.0, kExactTol);
  EXPECT_NEAR(feature(f, kSkew, 7), 0.0, kExactTol);  // symmetric
  // Discrete uniform on 0..N-1: variance (N²-1)/12, kurtosis 0.6 (3N²-7)/(N²-1).
  EXPECT_NEAR(feature(f, kKurt, 7), 0.6 * (3 * n2 - 7) / (n2 - 1), kExactTol);
  EXPECT_NEAR(feature(f, kAcf0, 7), (n2 - 1) / 12.0, 1e-9);
  // R(lag) = 1/(N-lag) sum_{i<N-lag} (i-62)(i+lag-62), summed here term by term.
  for (int j = 0; j < 11; ++j) {
    const int lag = 5 * j;
    double sum = 0.0;
    for (int i = 0; i < kN - lag; ++i) sum += (i - 62.0) * (i + lag - 62.0);
    EXPECT_NEAR(feature(f, kAcf0 + j, 7), sum / (kN - lag), 1e-9) << "lag " << lag;
  }
}

TEST(ExtractFeatures, PeriodicSequenceHasFlatUnbiasedAutocorrelation) {
  // 1, -1, 0, 0, 0 repeated: mean 0, and s_{i+5k} = s_i, so the unbiased R(5k) is
  // 2(25-k)/(125-5k) = 0.4 at every lag (a biased 1/N estimate would fall linearly).
  const Eigen::VectorXd f = extract_features(all_channels([](int i) {
    return i % 5 == 0 ? 1.0 : (i % 5 == 1 ? -1.0 : 0.0);
  }));
  EXPECT_EQ(feature(f, kMean, 0), 0.0);
  for (int j = 0; j < 11; ++j) EXPECT_NEAR(feature(f, kAcf0 + j, 0), 0.4, kExactTol) << j;
}

TEST(ExtractFeatures, SkewnessAndKurtosisOfOneOutlier) {
  // 124 zeros and one 125: mean 1, deviations -1 (x124) and 124 (x1).
  // m2 = 124, m3 = 124*123, m4 = 124*15253 -> skewness 123/sqrt(124), kurtosis 15253/124.
  const Eigen::VectorXd f = extract_features(all_channels([](int i) { return i == 17 ? 125.0 : 0.0; }));
  EXPECT_NEAR(feature(f, kMean, 3), 1.0, kExactTol);
  EXPECT_NEAR(feature(f, kAcf0, 3), 124.0, 1e-10);
  EXPECT_NEAR(feature(f, kSkew, 3), 123.0 / std::sqrt(124.0), 1e-10);
  EXPECT_NEAR(feature(f, kKurt, 3), 15253.0 / 124.0, 1e-10);  // not excess kurtosis
}

TEST(ExtractFeatures, SinusoidAtABinFrequency) {
  // A cos(2 pi k i / N) + offset: |S_DFT(k)| = N A / 2 at k * 25/125 Hz; the offset is
  // DC, which is not a peak; no other peak rises above rounding noise.
  const double amplitude = 3.0;
  const Eigen::VectorXd f = extract_features(all_channels([&](int i) { return 9.81 + cosine(amplitude, 10, i); }));
  for (int c : {0, 22, 44}) {
    EXPECT_NEAR(feature(f, kPeak1, c), kN * amplitude / 2, kSpectrumTol * kN * amplitude);
    EXPECT_DOUBLE_EQ(feature(f, kFreq1, c), 2.0);
    for (int j = 1; j < 5; ++j) {  // fewer than five peaks: the rest are 0 at 0 Hz
      EXPECT_EQ(feature(f, kPeak1 + j, c), 0.0);
      EXPECT_EQ(feature(f, kFreq1 + j, c), 0.0);
    }
    EXPECT_NEAR(feature(f, kMean, c), 9.81, kExactTol);
    EXPECT_NEAR(feature(f, kAcf0, c), amplitude * amplitude / 2, kExactTol);
  }
}

TEST(ExtractFeatures, PeaksSortedByMagnitudeAndOnlyTheFiveLargest) {
  // Amplitudes 1..6 at bins 5, 10, ..., 30 plus the edge bins 1 and 62 (amplitude 0.5):
  // the five largest are 6..2 at 6.0, 5.0, 4.0, 3.0, 2.0 Hz.
  const Eigen::VectorXd f = extract_features(all_channels([](int i) {
    double v = cosine(0.5, 1, i) + cosine(0.5, 62, i);
    for (int a = 1; a <= 6; ++a) v += cosine(a, 5 * a, i);
    return v;
  }));
  for (int j = 0; j < 5; ++j) {
    EXPECT_NEAR(feature(f, kPeak1 + j, 11), kN * (6 - j) / 2.0, kSpectrumTol * kN * 6) << j;
    EXPECT_NEAR(feature(f, kFreq1 + j, 11), (6 - j) * 5 * kBinHz, kExactTol) << j;
  }
}

TEST(ExtractFeatures, EdgeBinsCountAsPeaks) {
  // Bin 1 (0.2 Hz, next to the excluded DC) and bin 62 (12.4 Hz, the last one-sided bin).
  const Eigen::VectorXd f = extract_features(all_channels([](int i) { return cosine(2.0, 1, i) + cosine(1.0, 62, i); }));
  EXPECT_NEAR(feature(f, kPeak1, 0), kN * 2.0 / 2, kSpectrumTol * kN);
  EXPECT_NEAR(feature(f, kFreq1, 0), 0.2, kExactTol);
  EXPECT_NEAR(feature(f, kPeak1 + 1, 0), kN * 1.0 / 2, kSpectrumTol * kN);
  EXPECT_NEAR(feature(f, kFreq1 + 1, 0), 12.4, kExactTol);
  EXPECT_EQ(feature(f, kPeak1 + 2, 0), 0.0);
}

/// Peaks by the documented rule on a naive O(N²) DFT of the raw signal.
std::vector<std::pair<double, int>> naive_peaks(const Segment& s, int c) {
  std::vector<double> mag(kN / 2 + 2, -1.0);
  for (int k = 1; k <= kN / 2; ++k) {
    std::complex<double> x = 0.0;
    for (int i = 0; i < kN; ++i) x += s(i, c) * std::polar(1.0, -2.0 * std::numbers::pi * k * i / kN);
    mag[static_cast<std::size_t>(k)] = std::abs(x);
  }
  mag[0] = -1.0;  // DC excluded; the ends compare against "nothing"
  std::vector<std::pair<double, int>> peaks;
  for (int k = 1; k <= kN / 2; ++k) {
    const auto u = static_cast<std::size_t>(k);
    if (mag[u] > mag[u - 1] && mag[u] >= mag[u + 1]) peaks.emplace_back(mag[u], k);
  }
  std::sort(peaks.begin(), peaks.end(), [](auto a, auto b) { return a.first > b.first; });
  peaks.resize(5);
  return peaks;
}

TEST(ExtractFeatures, MatchesNaiveDftOnRandomSignals) {
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  Segment s(kN, kC);
  for (int c = 0; c < kC; ++c)
    for (int i = 0; i < kN; ++i) s(i, c) = 5.0 * c + noise(rng) + cosine(2.0, c + 1, i);
  const Eigen::VectorXd f = extract_features(s);
  for (int c = 0; c < kC; ++c) {
    const auto peaks = naive_peaks(s, c);
    for (int j = 0; j < 5; ++j) {
      EXPECT_NEAR(feature(f, kPeak1 + j, c), peaks[static_cast<std::size_t>(j)].first,
                  kSpectrumTol * peaks[0].first) << c << "/" << j;
      EXPECT_NEAR(feature(f, kFreq1 + j, c), peaks[static_cast<std::size_t>(j)].second * kBinHz, kExactTol)
          << c << "/" << j;
    }
    EXPECT_NEAR(feature(f, kMin, c), s.col(c).minCoeff(), 0.0);
    EXPECT_NEAR(feature(f, kMax, c), s.col(c).maxCoeff(), 0.0);
    EXPECT_NEAR(feature(f, kMean, c), s.col(c).mean(), kExactTol * (5.0 * c + 1));
  }
}

TEST(ExtractFeatures, ChannelsGoToTheirOwnColumns) {
  Segment s = Segment::Zero(kN, kC);
  for (int i = 0; i < kN; ++i) s(i, 37) = cosine(1.0, 20, i);  // LL.y-acc only
  const Eigen::VectorXd f = extract_features(s);
  const std::vector<std::string> names = feature_names();
  EXPECT_EQ(names[kFreq1 * kC + 37], "LL.y-acc.dft-freq-1");
  EXPECT_NEAR(feature(f, kFreq1, 37), 4.0, kExactTol);
  for (int c = 0; c < kC; ++c)
    if (c != 37) {
      EXPECT_EQ(feature(f, kPeak1, c), 0.0) << names[kPeak1 * kC + c];
    }
}

TEST(ExtractFeatures, RejectsBadSegments) {
  EXPECT_THROW(extract_features(Segment::Zero(124, kC)), std::invalid_argument);
  EXPECT_THROW(extract_features(Segment::Zero(kN, 44)), std::invalid_argument);
  Segment s = Segment::Zero(kN, kC);
  s(3, 2) = std::numeric_limits<double>::quiet_NaN();
  try {
    extract_features(s);
    ADD_FAILURE() << "NaN accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.line(), 4u);
    EXPECT_EQ(e.field(), "T.z-acc");
  }
  Dataset d;
  for (int i = 0; i < 20; ++i) {
    d.signals.push_back(Segment::Random(kN, kC));
    d.source.push_back("seg" + std::to_string(i));
  }
  d.signals[17](100, 40) = -std::numeric_limits<double>::infinity();  // in a varying channel
  try {
    extract_features(d, 2);
    ADD_FAILURE() << "inf accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.file(), "seg17");
    EXPECT_EQ(e.line(), 101u);
    EXPECT_EQ(e.field(), "LL.y-gyro");  // channel 40 = 9 * 4 + 4
  }
  d.signals[17] = Segment::Zero(kN, 44);
  EXPECT_THROW(extract_features(d, 1), std::invalid_argument);
}

TEST(ExtractFeatures, DatasetMatrixEqualsPerSegmentAndIsThreadIndependent) {
  const Dataset d = load_dataset(embedded_data_path(), {.subjects = {0, 5}, .activities = {}});
  ASSERT_EQ(d.size(), 76u);
  const Eigen::MatrixXd one = extract_features(d, 1);
  const Eigen::MatrixXd two = extract_features(d, 2);
  ASSERT_EQ(one.rows(), 76);
  ASSERT_EQ(one.cols(), kNumFeatures);
  EXPECT_TRUE(one.allFinite());
  EXPECT_EQ((one - two).cwiseAbs().maxCoeff(), 0.0);  // bitwise identical
  for (Eigen::Index i : {0, 41, 75})
    EXPECT_EQ((one.row(i).transpose() - extract_features(d.signals[static_cast<std::size_t>(i)])).cwiseAbs().maxCoeff(), 0.0);
  // Real a01/p1/s01.txt: min/max/mean of T.x-acc straight from the signal.
  EXPECT_EQ(one(0, kMin * kC), d.signals[0].col(0).minCoeff());
  EXPECT_EQ(one(0, kMax * kC), d.signals[0].col(0).maxCoeff());
  EXPECT_NEAR(one(0, kMean * kC), d.signals[0].col(0).mean(), kExactTol * 10);
}

TEST(MinMaxScaler, MapsTrainingRangeToUnitInterval) {
  Eigen::MatrixXd X(3, 3);
  X << 1, 5, -2,
       3, 5, 0,
       2, 5, 2;
  MinMaxScaler scaler;
  scaler.fit(X);
  EXPECT_EQ(scaler.min, (Eigen::RowVectorXd(3) << 1, 5, -2).finished());
  EXPECT_EQ(scaler.range, (Eigen::RowVectorXd(3) << 2, 0, 4).finished());
  const Eigen::MatrixXd Y = scaler.transform(X);
  Eigen::MatrixXd expected(3, 3);
  expected << 0, 0, 0,
              1, 0, 0.5,
              0.5, 0, 1;
  EXPECT_EQ(Y, expected);
  Eigen::MatrixXd test(1, 3);
  test << 5, 7, -6;  // outside the fitted range: not clipped; constant column -> 0
  const Eigen::MatrixXd T = scaler.transform(test);
  EXPECT_EQ(T(0, 0), 2.0);
  EXPECT_EQ(T(0, 1), 0.0);
  EXPECT_EQ(T(0, 2), -1.0);
}

TEST(MinMaxScaler, RejectsMisuse) {
  MinMaxScaler scaler;
  EXPECT_THROW(scaler.transform(Eigen::MatrixXd::Zero(2, 2)), std::invalid_argument);
  EXPECT_THROW(scaler.fit(Eigen::MatrixXd(0, 3)), std::invalid_argument);
  scaler.fit(Eigen::MatrixXd::Identity(2, 2));
  EXPECT_THROW(scaler.transform(Eigen::MatrixXd::Zero(2, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace isense::har
