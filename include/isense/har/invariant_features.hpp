#pragma once
/// "isense-invariant-v1": 2,695 orientation-robust features of a DSA segment, matching the
/// numpy/scipy reference bench/peers/har_invariant_features.py to ~1e-9 relative.
///
/// Signals (per unit u in T, RA, LA, RL, LL; a, w, m = acc, gyro, mag 3-vectors per sample;
/// g_u = mean_t(a) / |mean_t(a)|, the gravity direction):
///   "<u>.acc-norm" |a|, "<u>.gyro-norm" |w|            (10 norm signals, acc units first)
///   "<u>.x-acc" ... "<u>.z-mag"                         (the 45 raw channels, file order)
///   "<u>.acc-vert" a·g, "<u>.acc-horiz" |a - (a·g)g|, "<u>.gyro-vert", "<u>.gyro-horiz",
///   "<u>.mag-norm" |m|, "<u>.mag-vert" m·g             (30 gravity-frame signals, in this
///                                                       order, each over the 5 units)
/// Per-signal statistics "<sig>.<stat>": mean, lstd = log(std + 1e-6) (population std),
/// min, max, pct-10/25/50/75/90 (numpy linear interpolation), skew = m3/m2^1.5, kurt =
/// log(m4/m2² + 1e-6) (Pearson). Constant signal (m2 <= 1e-24·max(1, mean²); scipy gives
/// NaN): skew = 0, m4/m2² = 3.
/// Spectra: P_k = |rfft((x - mean)·hann125)_k|², k = 0..62, f_k = k/5 Hz. Bands 1..9 =
/// bins [1,2] [3,5] [6,7] [8,10] [11,15] [16,20] [21,30] [31,45] [46,62]; lband-b =
/// log(B_b + 1e-9), fband-b = B_b / (sum B + 1e-9), domf = f at the first argmax of P_1..62,
/// sent = -sum p log(p + 1e-12), p = P_k / (sum_{1..62} P + 1e-12).
///
/// Layout (offset: count, order; "C-inner" = the channel index varies fastest):
///      0: 110  norm-signal stats: mean, lstd, min, max (10 each), pct (5 quantiles x 10),
///                skew, kurt (10 each)
///    110: 495  raw-channel stats, same 11-stat layout over 45 channels
///    605: 200  norm-signal spectra: lband (9 bands x 10), fband (9 x 10), domf, sent (10 each)
///    805: 600  spectra of the 30 acc/gyro channels (T.x-acc..T.z-gyro, RA..., LL...),
///                same 20-value layout over 30 channels
///   1405: 250  "<sig>.acf-L": sum_t x_t x_{t+L} / (sum x² + 1e-9) of the centred norm
///                signals, L = 2, 4, ..., 50 (lag outer, 10 signals inner)
///   1655:  15  "<u>.gdir-x/y/z" (unit outer)
///   1670:   5  "<u>.magdip" = mean(m)·g / (|mean(m)| + 1e-9)
///   1675:   5  "<u>.magrot" = log(sum_axes std_t(m / (|m| + 1e-9)) + 1e-6)
///   1680:  45  "xcorr.<s>.<t>": mean_t z_s z_t, z = (x - mean)/(std + 1e-9), the pairs
///                s < t of the 10 norm signals (row-major upper triangle)
///   1725:  30  "<u>.acc.axcorr-xy/xz/yz", then "<u>.gyro.axcorr-..." (unit outer)
///   1755:  10  "<sig>.jerk" = log(mean_t |x_{t+1} - x_t| + 1e-6), norm signals
///   1765: 330  gravity-frame stats (11-stat layout over 30 signals)      } invariant under
///   2095: 540  gravity-frame lband, fband (9 x 30 each)                  } any rotation of
///   2635:  60  "xcorr.<s>.<t>" within each of the 6 five-unit blocks    } each unit: [1765,
///                (acc-vert, acc-horiz, ..., mag-vert), 10 pairs each    }  2695)
/// bench/peers/har_invariant_features.py is the numpy reference of both parts.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "isense/har/dataset.hpp"

namespace isense::har {

inline constexpr const char* kInvariantFeatureSet = "isense-invariant-v1";
inline constexpr int kNumInvariantFeatures = 2695;
/// First feature of the gravity-frame block: [offset, 2695) depends only
/// on gravity projections and norms, so it is unchanged when any unit is rotated.
inline constexpr int kInvariantGravityFrameOffset = 1765;

/// Names in feature order, e.g. "RL.acc-vert.pct-25", "RA.x-gyro.lband-3",
/// "xcorr.T-acc-norm.RA-acc-norm", "LL.gdir-z"; all unique.
std::vector<std::string> invariant_feature_names();

/// Features of one 125 x 45 segment. Throws std::invalid_argument on a wrong shape, and
/// naming the feature (and the first non-finite input cell, if any) when a value is not
/// finite, e.g. a NaN input or a zero mean acceleration (no gravity direction).
Eigen::VectorXd extract_invariant_features(const Segment& segment);

/// N x 2695 feature matrix, one row a segment, computed on `threads` workers (0 = default).
Eigen::MatrixXd extract_invariant_features(const Dataset& data, unsigned threads = 0);

}  // namespace isense::har
