#include "isense/core/kdtree.hpp"

#include <nanoflann.hpp>

#include <stdexcept>

#include "isense/core/parallel.hpp"

namespace isense::core {
namespace {

struct Cloud {
  PointSet pts;
  std::size_t kdtree_get_point_count() const { return static_cast<std::size_t>(pts.rows()); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const {
    return pts(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d));
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

template <int D>
using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, D,
                                                 std::size_t>;
constexpr std::size_t kLeafSize = 10;

}  // namespace

struct KdTree::Impl {
  Cloud cloud;
  std::unique_ptr<Tree<2>> t2;
  std::unique_ptr<Tree<3>> t3;

  template <class F>
  decltype(auto) visit(F&& f) const {
    if (t2) return f(*t2);
    return f(*t3);
  }
};

KdTree::KdTree(const PointSet& points) : impl_(std::make_unique<Impl>()) {
  validate_point_set(points, "KdTree");
  impl_->cloud.pts = points;
  const nanoflann::KDTreeSingleIndexAdaptorParams params(kLeafSize);
  if (points.cols() == 2) {
    impl_->t2 = std::make_unique<Tree<2>>(2, impl_->cloud, params);
    impl_->t2->buildIndex();
  } else {
    impl_->t3 = std::make_unique<Tree<3>>(3, impl_->cloud, params);
    impl_->t3->buildIndex();
  }
}

KdTree::~KdTree() = default;
KdTree::KdTree(KdTree&&) noexcept = default;
KdTree& KdTree::operator=(KdTree&&) noexcept = default;

int KdTree::dim() const { return static_cast<int>(impl_->cloud.pts.cols()); }
std::size_t KdTree::size() const { return static_cast<std::size_t>(impl_->cloud.pts.rows()); }

std::pair<std::size_t, double> KdTree::nearest(const double* query) const {
  std::size_t index = 0;
  double sq = 0;
  nanoflann::KNNResultSet<double, std::size_t> result(1);
  result.init(&index, &sq);
  impl_->visit([&](const auto& tree) { tree.findNeighbors(result, query, nanoflann::SearchParams(0)); });
  return {index, sq};
}

void KdTree::knn(const double* query, std::size_t k, std::vector<std::size_t>& indices,
                 std::vector<double>& sq_dists) const {
  k = std::min(k, size());
  indices.resize(k);
  sq_dists.resize(k);
  nanoflann::KNNResultSet<double, std::size_t> result(k);
  result.init(indices.data(), sq_dists.data());
  impl_->visit([&](const auto& tree) { tree.findNeighbors(result, query, nanoflann::SearchParams(0)); });
}

const std::vector<std::size_t>& KdTree::spatial_order() const {
  return impl_->visit([](const auto& tree) -> const std::vector<std::size_t>& { return tree.vAcc; });
}

Eigen::VectorXd KdTree::nearest_sq_dists(const PointSet& queries, unsigned threads,
                                         const std::vector<std::size_t>* order) const {
  if (queries.cols() != dim())
    throw std::invalid_argument("KdTree: query dimension " + std::to_string(queries.cols()) +
                                " differs from tree dimension " + std::to_string(dim()));
  Eigen::VectorXd out(queries.rows());
  const std::size_t n = static_cast<std::size_t>(queries.rows());
  if (order && order->size() != n) throw std::invalid_argument("KdTree: query order has the wrong length");
  constexpr std::size_t kChunk = 4096;
  parallel_for((n + kChunk - 1) / kChunk, [&](std::size_t c) {
    const std::size_t end = std::min(n, (c + 1) * kChunk);
    for (std::size_t k = c * kChunk; k < end; ++k) {
      const auto i = static_cast<Eigen::Index>(order ? (*order)[k] : k);
      out(i) = nearest(queries.row(i).data()).second;
    }
  }, threads);
  return out;
}

}  // namespace isense::core
