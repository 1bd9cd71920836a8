#pragma once
/// Nearest-neighbour queries on 2-D/3-D point sets (nanoflann k-d tree).
#include <memory>
#include <vector>

#include "isense/core/point_set.hpp"

namespace isense::core {

class KdTree {
 public:
  /// Builds over `points` (copied). Throws std::invalid_argument on an empty or bad set.
  explicit KdTree(const PointSet& points);
  ~KdTree();
  KdTree(KdTree&&) noexcept;
  KdTree& operator=(KdTree&&) noexcept;

  int dim() const;
  std::size_t size() const;
  /// Index of the nearest point and its squared distance.
  std::pair<std::size_t, double> nearest(const double* query) const;
  /// Indices of the k nearest points, nearest first, with squared distances.
  void knn(const double* query, std::size_t k, std::vector<std::size_t>& indices,
           std::vector<double>& sq_dists) const;
  /// Squared nearest distance of every row of `queries` (same dimension). Queries run in
  /// `order` when given (e.g. another tree's spatial_order()): neighbouring queries then
  /// walk the same tree nodes, which is about twice as fast as a random order.
  Eigen::VectorXd nearest_sq_dists(const PointSet& queries, unsigned threads = 1,
                                   const std::vector<std::size_t>* order = nullptr) const;
  /// The tree's permutation of the point indices: points in leaf order, spatially coherent.
  const std::vector<std::size_t>& spatial_order() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isense::core
