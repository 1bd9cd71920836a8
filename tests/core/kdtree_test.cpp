#include "isense/core/kdtree.hpp"

#include <gtest/gtest.h>

#include <random>

#include "isense/core/parallel.hpp"

namespace isense::core {
namespace {

TEST(KdTree, NearestAndKnnMatchBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 10);
  for (int dim : {2, 3}) {
    PointSet p(1000, dim), q(200, dim);
    for (Eigen::Index i = 0; i < p.size(); ++i) p.data()[i] = u(rng);
    for (Eigen::Index i = 0; i < q.size(); ++i) q.data()[i] = u(rng);
    const KdTree tree(p);
    const Eigen::VectorXd fast = tree.nearest_sq_dists(q, 2);
    std::vector<std::size_t> idx;
    std::vector<double> d2;
    for (Eigen::Index i = 0; i < q.rows(); ++i) {
      std::vector<double> all(static_cast<std::size_t>(p.rows()));
      for (Eigen::Index j = 0; j < p.rows(); ++j) all[static_cast<std::size_t>(j)] = (p.row(j) - q.row(i)).squaredNorm();
      std::vector<double> sorted = all;
      std::sort(sorted.begin(), sorted.end());
      EXPECT_DOUBLE_EQ(fast(i), sorted[0]);
      tree.knn(q.row(i).data(), 5, idx, d2);
      ASSERT_EQ(idx.size(), 5u);
      for (int k = 0; k < 5; ++k) {
        EXPECT_DOUBLE_EQ(d2[static_cast<std::size_t>(k)], sorted[static_cast<std::size_t>(k)]);
        EXPECT_DOUBLE_EQ(all[idx[static_cast<std::size_t>(k)]], sorted[static_cast<std::size_t>(k)]);
      }
    }
  }
}

TEST(KdTree, RejectsEmptyAndWrongDimension) {
  EXPECT_THROW(KdTree(PointSet(0, 2)), std::invalid_argument);
  EXPECT_THROW(KdTree(PointSet::Zero(3, 4)), std::invalid_argument);
  const KdTree t(PointSet::Zero(3, 2));
  EXPECT_THROW(t.nearest_sq_dists(PointSet::Zero(2, 3)), std::invalid_argument);
}

TEST(ParallelFor, VisitsEveryIndexOnceAndRethrows) {
  std::vector<int> hits(10007, 0);
  parallel_for(hits.size(), [&](std::size_t i) { hits[i]++; }, 2);
  for (int h : hits) EXPECT_EQ(h, 1);
  EXPECT_THROW(parallel_for(100, [](std::size_t i) {
    if (i == 42) throw std::runtime_error("boom");
  }, 2), std::runtime_error);
}

}  // namespace
}  // namespace isense::core
