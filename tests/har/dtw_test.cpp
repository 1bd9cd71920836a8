// DTW (thesis Sec. 4.4.2.5): the distance against a hand-worked DP and the naive
// recursion, its lower bounds, and DTW₁/DTW₂ against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "har/dtw_kernel.hpp"
#include "isense/har/dtw.hpp"
#include "models_synthetic.hpp"
#include "models_test_util.hpp"

namespace isense::har {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> random_sequence(testing::Normal& rng, int n, bool integer_grid) {
  std::vector<double> s(static_cast<std::size_t>(n));
  for (double& v : s) v = integer_grid ? std::floor(4.0 * rng.uniform()) : rng.uniform();
  return s;
}

TEST(DtwDistance, HandWorkedExample) {
  // a = [1 3 4 9], b = [1 2 8 9]. Costs |a_i − b_j|:     Accumulated D (unconstrained):
  //   a0=1: 0 1 7 8                                      0  1  8 16
  //   a1=3: 2 1 5 6                                      2  1  6 12
  //   a2=4: 3 2 4 5                                      5  3  5 10
  //   a3=9: 8 7 1 0                                     13 10  4  4
  // e.g. D(2,2) = 4 + min(D(1,1)=1, D(1,2)=6, D(2,1)=3) = 5; D(3,3) = 0 + min(5, 10, 4) = 4.
  // Window 1 drops the corners and keeps the same optimum; window 0 is L1 = 0+1+4+0 = 5.
  // Row minima 0, 1, 3, 4: abandoning above 2.5 stops at row 2, above 3.5 at row 3.
  const std::vector<double> a{1, 3, 4, 9}, b{1, 2, 8, 9};
  EXPECT_EQ(dtw_distance(a.data(), b.data(), 4, -1, kInf), 4.0);
  EXPECT_EQ(dtw_distance(a.data(), b.data(), 4, 3, kInf), 4.0);
  EXPECT_EQ(dtw_distance(a.data(), b.data(), 4, 1, kInf), 4.0);
  EXPECT_EQ(dtw_distance(a.data(), b.data(), 4, 0, kInf), 5.0);
  EXPECT_EQ(dtw_distance(a.data(), b.data(), 4, -1, 4.0), 4.0);
  EXPECT_EQ(dtw_distance(a.data(), b.data(), 4, -1, 3.5), kInf);
  EXPECT_EQ(dtw_distance(a.data(), b.data(), 4, -1, 2.5), kInf);
  EXPECT_EQ(dtw_distance(a.data(), a.data(), 4, -1, 0.0), 0.0);
}

TEST(DtwDistance, RejectsBadArguments) {
  const double a[1] = {0.0};
  EXPECT_THROW(dtw_distance(a, a, 0, -1, kInf), std::invalid_argument);
  EXPECT_THROW(dtw_distance(nullptr, a, 1, -1, kInf), std::invalid_argument);
}

TEST(DtwDistance, EqualsTheNaiveRecursionWithAndWithoutWindowAndAbandoning) {
  testing::Normal rng(11);
  int abandoned = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 1 + trial % 40;
    const bool grid = trial % 3 == 0;
    const auto a = random_sequence(rng, n, grid), b = random_sequence(rng, n, grid);
    const int w = trial % 5 == 0 ? -1 : (trial / 5) % (n + 1);
    const double ref = testing::naive_dtw(a, b, w);
    ASSERT_EQ(dtw_distance(a.data(), b.data(), n, w, kInf), ref) << "n " << n << " w " << w;
    // Abandoning: exact whenever the distance is within the threshold, else +∞ or exact.
    const double threshold = ref * (0.5 + rng.uniform());
    const double got = dtw_distance(a.data(), b.data(), n, w, threshold);
    if (ref <= threshold) {
      ASSERT_EQ(got, ref);
    } else {
      ASSERT_TRUE(got == kInf || got == ref);
      abandoned += got == kInf;
    }
  }
  EXPECT_GT(abandoned, 100);  // the early exit is exercised
}

TEST(DtwLowerBounds, NeverExceedTheDistance) {
  testing::Normal rng(12);
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 1 + trial % 35;
    const auto a = random_sequence(rng, n, trial % 2 == 0), b = random_sequence(rng, n, false);
    const int w = detail::dtw_band(n, trial % 4 == 0 ? -1 : trial % (n + 1));
    const double d = testing::naive_dtw(a, b, w);
    std::vector<double> up(static_cast<std::size_t>(n)), lo(static_cast<std::size_t>(n));
    EXPECT_LE(detail::lb_kim(a.data(), b.data(), n, w), d);
    detail::dtw_envelope(a.data(), n, w, up.data(), lo.data());
    EXPECT_LE(detail::lb_keogh(b.data(), up.data(), lo.data(), n), d);
    for (int i = 0; i < n; ++i) {  // the envelope is the band's max/min
      double hi = -kInf, low = kInf;
      for (int j = std::max(0, i - w); j <= std::min(n - 1, i + w); ++j) {
        hi = std::max(hi, a[std::size_t(j)]);
        low = std::min(low, a[std::size_t(j)]);
      }
      ASSERT_EQ(up[std::size_t(i)], hi);
      ASSERT_EQ(lo[std::size_t(i)], low);
    }
    detail::dtw_envelope(b.data(), n, w, up.data(), lo.data());
    EXPECT_LE(detail::lb_keogh(a.data(), up.data(), lo.data(), n), d);
  }
}

struct DtwData {
  testing::LabelledSet train, test;
};

DtwData dtw_data(bool integer_grid, std::uint64_t seed) {
  testing::Normal rng(seed);
  DtwData d;
  auto fill = [&](testing::LabelledSet& s, int rows) {
    s.X.resize(rows, 12);
    s.y.resize(rows);
    for (int r = 0; r < rows; ++r) {
      const auto v = random_sequence(rng, 12, integer_grid);
      for (int f = 0; f < 12; ++f) s.X(r, f) = v[std::size_t(f)] + 0.3 * (r % 3) * (f % 2);
      s.y[r] = r % 3;  // class 2 shifted more: not all classes alike
    }
  };
  fill(d.train, 300);
  fill(d.test, 80);
  return d;
}

TEST(Dtw2, EqualsBruteForceOneNearestNeighbour) {
  for (const int window : {-1, 0, 2}) {
    for (const bool grid : {false, true}) {
      const DtwData d = dtw_data(grid, 20 + static_cast<std::uint64_t>(window + 1));
      ClassifierOptions o;
      o.dtw_window = window;
      o.threads = 2;
      Dtw2 dtw(o);
      dtw.fit(d.train.X, d.train.y, 4);  // class 3 absent
      const Eigen::VectorXi pred = dtw.predict(d.test.X);
      const Eigen::MatrixXd scores = dtw.scores(d.test.X);
      const auto nearest = dtw.nearest(d.test.X);
      for (Eigen::Index q = 0; q < d.test.X.rows(); ++q) {
        const auto qs = testing::row_vector(d.test.X, q);
        std::vector<double> per_class(4, kInf);
        double best = kInf;
        int best_label = -1;
        for (Eigen::Index j = 0; j < d.train.X.rows(); ++j) {
          const double dist = testing::naive_dtw(qs, testing::row_vector(d.train.X, j), window);
          const int c = d.train.y[j];
          per_class[std::size_t(c)] = std::min(per_class[std::size_t(c)], dist);
          if (dist < best || (dist == best && c < best_label)) {
            best = dist;
            best_label = c;
          }
        }
        ASSERT_EQ(pred[q], best_label) << "window " << window << " query " << q;
        ASSERT_EQ(nearest.distance[q], best);
        for (int c = 0; c < 3; ++c) ASSERT_EQ(scores(q, c), -per_class[std::size_t(c)]);
        ASSERT_EQ(scores(q, 3), std::numeric_limits<double>::lowest());
      }
    }
  }
}

TEST(Dtw1, NearestClassMeanUnderDtw) {
  const DtwData d = dtw_data(false, 31);
  Dtw1 dtw;
  dtw.fit(d.train.X, d.train.y, 3);
  const Eigen::MatrixXd s = dtw.scores(d.test.X);
  for (Eigen::Index q = 0; q < d.test.X.rows(); ++q)
    for (int c = 0; c < 3; ++c)
      ASSERT_EQ(s(q, c), -testing::naive_dtw(testing::row_vector(d.test.X, q),
                                             testing::row_vector(dtw.means(), c), -1));
  const Eigen::VectorXi pred = dtw.predict(d.test.X);
  for (Eigen::Index q = 0; q < s.rows(); ++q) {
    Eigen::Index best;
    s.row(q).maxCoeff(&best);
    EXPECT_EQ(pred[q], best);
  }
}

}  // namespace
}  // namespace isense::har

namespace isense::har {
namespace {

TEST(DtwBatch, EveryInstructionSetGivesTheScalarBits) {
  testing::Normal rng(41);
  const double inf = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 70;  // past the kernel's stack buffer (64)
    const int w = detail::dtw_band(n, trial % 3 == 0 ? -1 : trial % (n + 1));
    const auto a = random_sequence(rng, n, trial % 2 == 0);
    std::vector<std::vector<double>> b;
    const double* ptr[detail::kDtwLanes];
    double abandon[detail::kDtwLanes], scalar[detail::kDtwLanes], buf[2 * 71];
    for (int l = 0; l < detail::kDtwLanes; ++l) b.push_back(random_sequence(rng, n, trial % 2 == 0));
    for (int l = 0; l < detail::kDtwLanes; ++l) {
      ptr[l] = b[std::size_t(l)].data();
      const double d = testing::naive_dtw(a, b[std::size_t(l)], w);
      abandon[l] = l % 3 == 0 ? inf : d * (0.6 + 0.2 * (l % 4));  // some lanes abandon
      scalar[l] = detail::dtw_kernel(a.data(), ptr[l], n, w, abandon[l], buf);
      ASSERT_TRUE(scalar[l] == d || (scalar[l] == inf && d > abandon[l]));
    }
    for (int variant = 0; variant < 3; ++variant) {
      double out[detail::kDtwLanes];
      if (!detail::dtw_kernel_batch_variant(variant, a.data(), ptr, n, w, abandon, out)) continue;
      for (int l = 0; l < detail::kDtwLanes; ++l) {
        const double d = testing::naive_dtw(a, b[std::size_t(l)], w);
        // A lane is exact unless it was abandoned (then its distance exceeds the limit).
        ASSERT_TRUE(out[l] == d || (out[l] == inf && d > abandon[l]))
            << "variant " << variant << " n " << n << " lane " << l;
        if (abandon[l] == inf) {
          ASSERT_EQ(out[l], scalar[l]);
        }
      }
    }
  }
}

}  // namespace
}  // namespace isense::har
