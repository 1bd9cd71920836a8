// "isense-invariant-v1" features: every value against the numpy reference
// (bench/peers/har_invariant_features.py -> tests/har/data/invariant_reference.csv) on six
// segments of the embedded subset, names, errors, a constant segment, a known spectrum and
// invariance of the gravity-frame block under a rotation of each unit.
#include "isense/har/invariant_features.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace isense::har {
namespace {

namespace fs = std::filesystem;

constexpr int kN = kSamplesPerSegment;
constexpr int kC = kNumChannels;
constexpr int kF = kNumInvariantFeatures;
constexpr double kRefTol = 1e-9;  // relative to max(1, |ref|)

const fs::path kReference = fs::path(ISENSE_SOURCE_DIR) / "tests" / "har" / "data" / "invariant_reference.csv";

struct Reference {
  int activity, subject, segment;  // 0-based, parsed from "aNN/pK/sMM.txt"
  std::string member;
  std::vector<double> values;
};

std::vector<Reference> read_reference() {
  std::ifstream in(kReference);
  if (!in) throw std::runtime_error("cannot open " + kReference.string());
  std::vector<Reference> refs;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    Reference r;
    std::getline(fields, r.member, ',');
    if (std::sscanf(r.member.c_str(), "a%d/p%d/s%d.txt", &r.activity, &r.subject, &r.segment) != 3)
      throw std::runtime_error("bad member " + r.member);
    --r.activity, --r.subject, --r.segment;
    std::string v;
    while (std::getline(fields, v, ',')) r.values.push_back(std::strtod(v.c_str(), nullptr));
    refs.push_back(std::move(r));
  }
  return refs;
}

/// The embedded segments of `refs`, in the same order.
std::vector<Segment> load_reference_segments(const std::vector<Reference>& refs) {
  LoadOptions options;
  for (const auto& r : refs) options.activities.push_back(r.activity);
  const Dataset data = load_dataset(embedded_data_path(), options);
  std::vector<Segment> out;
  for (const auto& r : refs) {
    std::size_t i = 0;
    while (i < data.size() && !(data.activity[i] == r.activity && data.subject[i] == r.subject &&
                                data.segment[i] == r.segment))
      ++i;
    if (i == data.size()) throw std::runtime_error("embedded subset lacks " + r.member);
    out.push_back(data.signals[i]);
  }
  return out;
}

/// Loaded once: decompressing the subset dominates the test time.
const std::vector<Reference>& references() {
  static const std::vector<Reference> refs = read_reference();
  return refs;
}
const std::vector<Segment>& reference_segments() {
  static const std::vector<Segment> segments = load_reference_segments(references());
  return segments;
}

double scaled_error(double got, double ref) { return std::abs(got - ref) / std::max(1.0, std::abs(ref)); }

TEST(InvariantFeatureNames, CountUniqueAndExamples) {
  const std::vector<std::string> names = invariant_feature_names();
  ASSERT_EQ(names.size(), static_cast<std::size_t>(kF));
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  EXPECT_EQ(names[0], "T.acc-norm.mean");
  EXPECT_EQ(names[9], "LL.gyro-norm.mean");
  EXPECT_EQ(names[110], "T.x-acc.mean");
  EXPECT_EQ(names[805 + 2 * 30 + 9], "RA.x-gyro.lband-3");
  EXPECT_EQ(names[1655], "T.gdir-x");
  EXPECT_EQ(names[1680], "xcorr.T-acc-norm.RA-acc-norm");
  EXPECT_EQ(names[1725], "T.acc.axcorr-xy");
  EXPECT_EQ(names[1764], "LL.gyro-norm.jerk");
  EXPECT_EQ(names[kInvariantGravityFrameOffset], "T.acc-vert.mean");
  EXPECT_EQ(names[1765 + 5 * 30 + 3], "RL.acc-vert.pct-25");
  EXPECT_EQ(names.back(), "xcorr.RL-mag-vert.LL-mag-vert");
  EXPECT_STREQ(kInvariantFeatureSet, "isense-invariant-v1");
}

TEST(InvariantFeatures, MatchNumpyReference) {
  const std::vector<Reference>& refs = references();
  ASSERT_EQ(refs.size(), 6u);
  const std::vector<Segment>& segments = reference_segments();
  const std::vector<std::string> names = invariant_feature_names();
  double worst = 0.0;
  std::string worst_at;
  for (std::size_t s = 0; s < refs.size(); ++s) {
    ASSERT_EQ(refs[s].values.size(), static_cast<std::size_t>(kF)) << refs[s].member;
    const Eigen::VectorXd f = extract_invariant_features(segments[s]);
    for (int j = 0; j < kF; ++j) {
      const double ref = refs[s].values[static_cast<std::size_t>(j)], e = scaled_error(f(j), ref);
      EXPECT_LE(e, kRefTol) << refs[s].member << " " << names[static_cast<std::size_t>(j)] << ": " << f(j)
                            << " vs numpy " << ref;
      if (e > worst) worst = e, worst_at = refs[s].member + " " + names[static_cast<std::size_t>(j)];
    }
  }
  std::printf("max |c++ - numpy| / max(1, |numpy|) = %.3g (%s)\n", worst, worst_at.c_str());
}

TEST(InvariantFeatures, NamesMatchValues) {
  const Segment& s = reference_segments()[2];
  const Eigen::VectorXd f = extract_invariant_features(s);
  const std::vector<std::string> names = invariant_feature_names();
  auto at = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw std::runtime_error("no feature " + name);
    return f(it - names.begin());
  };
  const int la_x_mag = 9 * 2 + 6, ra_y_gyro = 9 * 1 + 4, rl = 9 * 3;
  EXPECT_EQ(at("LA.x-mag.max"), s.col(la_x_mag).maxCoeff());
  std::vector<double> v(s.col(ra_y_gyro).data(), s.col(ra_y_gyro).data() + kN);
  std::nth_element(v.begin(), v.begin() + 62, v.end());
  EXPECT_EQ(at("RA.y-gyro.pct-50"), v[62]);  // (n-1)/2 = 62: an exact order statistic
  const Eigen::Vector3d g = s.middleCols(rl, 3).colwise().mean().transpose();
  EXPECT_NEAR(at("RL.gdir-y"), g(1) / g.norm(), 1e-15);
  EXPECT_NEAR(at("RL.acc-vert.mean"), g.norm(), 1e-12);  // mean(a·ĝ) = |mean(a)|
  EXPECT_NEAR(at("RL.acc-norm.min"), s.middleCols(rl, 3).rowwise().norm().minCoeff(), 1e-12);
  const Eigen::VectorXd a = s.middleCols(0, 3).rowwise().norm(), b = s.middleCols(9, 3).rowwise().norm();
  const Eigen::VectorXd za = (a.array() - a.mean()) / (std::sqrt((a.array() - a.mean()).square().mean()) + 1e-9);
  const Eigen::VectorXd zb = (b.array() - b.mean()) / (std::sqrt((b.array() - b.mean()).square().mean()) + 1e-9);
  EXPECT_NEAR(at("xcorr.T-acc-norm.RA-acc-norm"), za.dot(zb) / kN, 1e-12);
}

TEST(InvariantFeatures, DatasetMatchesPerSegment) {
  Dataset data;  // 36 segments: three blocks of the parallel loop
  for (int copy = 0; copy < 6; ++copy)
    for (const Segment& s : reference_segments()) data.signals.push_back(s * (1.0 + 0.01 * copy));
  for (unsigned threads : {1u, 2u}) {
    const Eigen::MatrixXd X = extract_invariant_features(data, threads);
    ASSERT_EQ(X.rows(), static_cast<Eigen::Index>(data.size()));
    ASSERT_EQ(X.cols(), kF);
    for (std::size_t i = 0; i < data.size(); ++i)
      EXPECT_EQ(X.row(static_cast<Eigen::Index>(i)).transpose(), extract_invariant_features(data.signals[i]));
  }
  EXPECT_EQ(extract_invariant_features(Dataset{}).rows(), 0);
}

TEST(InvariantFeatures, WrongShapeThrows) {
  EXPECT_THROW(extract_invariant_features(Segment(Segment::Zero(kN - 1, kC))), std::invalid_argument);
  EXPECT_THROW(extract_invariant_features(Segment(Segment::Zero(kN, kC + 1))), std::invalid_argument);
  Dataset data;
  data.signals.push_back(Segment::Ones(kN, kC - 1));
  data.source.push_back("bad.txt");
  try {
    extract_invariant_features(data);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt"), std::string::npos) << e.what();
  }
}

/// A smooth synthetic segment: gravity on each unit's x axis, small motion elsewhere.
Segment synthetic() {
  Segment s(kN, kC);
  for (int t = 0; t < kN; ++t)
    for (int c = 0; c < kC; ++c)
      s(t, c) = (c % 9 == 0 ? 9.81 : c % 9 >= 6 ? 0.4 : 0.0) + 0.3 * std::sin(0.07 * (c + 1) * t + c);
  return s;
}

TEST(InvariantFeatures, NonFiniteInputThrowsNamingFeatureAndCell) {
  Segment s = synthetic();
  s(9, 13) = std::numeric_limits<double>::quiet_NaN();  // row 10, RA.y-gyro
  try {
    extract_invariant_features(s);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("feature RA.gyro-norm.mean"), std::string::npos) << what;
    EXPECT_NE(what.find("row 10, channel RA.y-gyro"), std::string::npos) << what;
  }
  s(9, 13) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(extract_invariant_features(s), std::invalid_argument);
  Dataset data;  // the Dataset overload names the source
  data.signals = {synthetic(), s};
  data.source = {"good.txt", "a02/p3/s04.txt"};
  try {
    extract_invariant_features(data, 2);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a02/p3/s04.txt: feature RA.gyro-norm.mean"), std::string::npos) << e.what();
  }
}

TEST(InvariantFeatures, ZeroMeanAccelerationThrowsNamingGravityDirection) {
  try {
    extract_invariant_features(Segment(Segment::Zero(kN, kC)));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("feature T.gdir-x"), std::string::npos) << e.what();
  }
}

TEST(InvariantFeatures, ConstantSegmentIsFinite) {
  Segment s(kN, kC);
  for (int c = 0; c < kC; ++c) s.col(c).setConstant(0.1 * (c + 1) - 2.0);  // non-zero acc means
  const Eigen::VectorXd f = extract_invariant_features(s);
  ASSERT_TRUE(f.allFinite());
  const std::vector<std::string> names = invariant_feature_names();
  for (int j = 0; j < kF; ++j) {
    const std::string& n = names[static_cast<std::size_t>(j)];
    auto ends_with = [&](const std::string& suffix) {
      return n.size() >= suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (ends_with(".skew")) {
      EXPECT_EQ(f(j), 0.0) << n;  // defined as 0
    } else if (ends_with(".kurt")) {
      EXPECT_EQ(f(j), std::log(3.0 + 1e-6)) << n;  // Pearson 3
    } else if (ends_with(".lstd")) {
      EXPECT_NEAR(f(j), std::log(1e-6), 1e-6) << n;  // std ~ 0
    }
  }
  // Raw-channel min/max/median are the constant itself.
  EXPECT_EQ(f(110 + 2 * kC + 7), 0.1 * 8 - 2.0);
  EXPECT_EQ(f(110 + 6 * kC + 7), 0.1 * 8 - 2.0);
}

TEST(InvariantFeatures, SpectrumOfASinusoidAgainstNaiveDft) {
  Segment s = synthetic();
  // T.x-acc: gravity plus a cosine at bin 12 (2.4 Hz, band 5 = bins 11..15) plus a weak
  // one at bin 40 (band 8).
  for (int t = 0; t < kN; ++t)
    s(t, 0) = 9.81 + std::cos(2.0 * std::numbers::pi * 12 * t / kN) +
              0.05 * std::sin(2.0 * std::numbers::pi * 40 * t / kN);
  const Eigen::VectorXd f = extract_invariant_features(s);
  // Naive DFT of the centred, np.hanning-windowed channel.
  const double mean = s.col(0).mean();
  std::vector<double> P(kN / 2 + 1);
  for (int k = 0; k <= kN / 2; ++k) {
    double re = 0.0, im = 0.0;
    for (int t = 0; t < kN; ++t) {
      const double w = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * t / (kN - 1));
      re += (s(t, 0) - mean) * w * std::cos(2.0 * std::numbers::pi * k * t / kN);
      im -= (s(t, 0) - mean) * w * std::sin(2.0 * std::numbers::pi * k * t / kN);
    }
    P[static_cast<std::size_t>(k)] = re * re + im * im;
  }
  const int bands[10] = {1, 3, 6, 8, 11, 16, 21, 31, 46, 63};
  double B[9], total = 1e-9, sum = 0.0, h = 0.0;
  for (int b = 0; b < 9; ++b) {
    B[b] = 0.0;
    for (int k = bands[b]; k < bands[b + 1]; ++k) B[b] += P[static_cast<std::size_t>(k)];
    total += B[b];
  }
  for (int k = 1; k <= kN / 2; ++k) sum += P[static_cast<std::size_t>(k)];
  for (int k = 1; k <= kN / 2; ++k) {
    const double p = P[static_cast<std::size_t>(k)] / (sum + 1e-12);
    h -= p * std::log(p + 1e-12);
  }
  const int base = 805, C = 30;  // acc/gyro channel spectra; T.x-acc is channel 0
  for (int b = 0; b < 9; ++b) {
    EXPECT_NEAR(f(base + b * C), std::log(B[b] + 1e-9), 1e-9) << "lband " << b + 1;
    EXPECT_NEAR(f(base + (9 + b) * C), B[b] / total, 1e-12) << "fband " << b + 1;
  }
  EXPECT_GT(f(base + (9 + 4) * C), 0.99);  // band 5 holds the main cosine
  EXPECT_NEAR(f(base + 18 * C), 2.4, 1e-12);  // domf
  EXPECT_NEAR(f(base + 19 * C), h, 1e-10);    // sent
}

/// Rotation matrix from a random unit quaternion.
Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  double q[4] = {n(rng), n(rng), n(rng), n(rng)};
  const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& v : q) v /= len;
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  Eigen::Matrix3d r;
  r << 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
      2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
      2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y);
  return r;
}

TEST(InvariantFeatures, GravityFrameBlockIsRotationInvariant) {
  const std::vector<Segment>& segments = reference_segments();
  std::mt19937 rng(7);
  // [1765, 2695) (inv2.py) plus the inv.py blocks built only from norms / gravity angles:
  // norm stats, norm spectra, acf, magdip, norm xcorr, jerk.
  const std::vector<std::pair<int, int>> invariant = {
      {0, 110}, {605, 805}, {1405, 1655}, {1670, 1675}, {1680, 1725}, {1755, 1765}, {kInvariantGravityFrameOffset, kF}};
  const std::vector<std::string> names = invariant_feature_names();
  double worst = 0.0;
  for (const Segment& original : segments) {
    Segment rotated = original;
    for (int u = 0; u < kNumUnits; ++u) {  // a different rotation per unit, same for its 3 sensors
      const Eigen::Matrix3d r = random_rotation(rng);
      for (int sensor = 0; sensor < 3; ++sensor) {
        const int c = 9 * u + 3 * sensor;
        rotated.middleCols(c, 3) = original.middleCols(c, 3) * r.transpose();
      }
    }
    const Eigen::VectorXd a = extract_invariant_features(original), b = extract_invariant_features(rotated);
    for (const auto& [first, last] : invariant)
      for (int j = first; j < last; ++j) {
        const double e = scaled_error(b(j), a(j));
        worst = std::max(worst, e);
        EXPECT_LE(e, 1e-9) << names[static_cast<std::size_t>(j)] << ": " << b(j) << " vs " << a(j);
      }
    EXPECT_GT((a.segment(1655, 15) - b.segment(1655, 15)).norm(), 1e-3);  // gdir does rotate
  }
  std::printf("max rotation change of the invariant blocks = %.3g\n", worst);
}

}  // namespace
}  // namespace isense::har
