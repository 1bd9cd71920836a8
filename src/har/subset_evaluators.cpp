// Subset evaluators for feature selection: k-fold cross-validation and hold-out.
//
// A search calls the evaluator tens of thousands of times on small column subsets, so each
// call must be cheap: the rows are stored once, grouped into contiguous blocks (folds), so a
// split's training and test matrices are a few column-segment copies, made into buffers that
// are reused between calls (fresh allocations cost page faults that dominated the run time).
#include <algorithm>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "har/learn_common.hpp"
#include "isense/core/error.hpp"
#include "isense/har/feature_selection.hpp"

namespace isense::har {
namespace {

/// Train on some blocks, test on one.
struct Split {
  std::vector<int> train_blocks;
  int test_block = 0;
  Eigen::VectorXi y_train, y_test;
};

/// Reusable per-call matrices, one pair per split.
struct Buffers {
  std::vector<Eigen::MatrixXd> train, test;
};

struct BlockData {
  Eigen::MatrixXd X;                 ///< rows grouped by block
  Eigen::VectorXi y;
  std::vector<Eigen::Index> start;   ///< block b = rows [start[b], start[b+1])
  std::vector<Split> splits;
  Eigen::Index test_rows = 0;        ///< rows tested over all splits
  int num_classes = 0;
  std::shared_ptr<const Classifier> prototype;
  std::mutex pool_mutex;
  std::vector<std::unique_ptr<Buffers>> pool;

  Eigen::Index block_rows(int b) const { return start[b + 1] - start[b]; }

  /// out = X(rows of `blocks`, f).
  void gather(const std::vector<int>& f, const std::vector<int>& blocks, Eigen::MatrixXd& out) const {
    Eigen::Index rows = 0;
    for (const int b : blocks) rows += block_rows(b);
    out.resize(rows, static_cast<Eigen::Index>(f.size()));  // no reallocation when unchanged
    for (std::size_t j = 0; j < f.size(); ++j) {
      Eigen::Index r = 0;
      for (const int b : blocks) {
        out.col(static_cast<Eigen::Index>(j)).segment(r, block_rows(b)) =
            X.col(f[j]).segment(start[b], block_rows(b));
        r += block_rows(b);
      }
    }
  }

  std::unique_ptr<Buffers> acquire() {
    std::lock_guard<std::mutex> lock(pool_mutex);
    if (pool.empty()) {
      auto b = std::make_unique<Buffers>();
      b->train.resize(splits.size());
      b->test.resize(splits.size());
      return b;
    }
    auto b = std::move(pool.back());
    pool.pop_back();
    return b;
  }

  void release(std::unique_ptr<Buffers> b) {
    std::lock_guard<std::mutex> lock(pool_mutex);
    pool.push_back(std::move(b));
  }
};

void check_subset(const std::vector<int>& f, Eigen::Index d) {
  if (f.empty()) throw std::invalid_argument("feature subset is empty");
  for (const int j : f)
    if (j < 0 || j >= d)
      throw std::invalid_argument("feature index " + std::to_string(j) + " outside [0, " +
                                  std::to_string(d) + ")");
}

Eigen::VectorXi block_labels(const BlockData& e, const std::vector<int>& blocks) {
  Eigen::Index rows = 0;
  for (const int b : blocks) rows += e.block_rows(b);
  Eigen::VectorXi out(rows);
  Eigen::Index r = 0;
  for (const int b : blocks) {
    out.segment(r, e.block_rows(b)) = e.y.segment(e.start[b], e.block_rows(b));
    r += e.block_rows(b);
  }
  return out;
}

/// Finishes `e` (labels of each split) and wraps it in the evaluator.
SubsetEvaluator make_evaluator(std::shared_ptr<BlockData> e) {
  for (auto& s : e->splits) {
    s.y_train = block_labels(*e, s.train_blocks);
    s.y_test = block_labels(*e, {s.test_block});
    e->test_rows += s.y_test.size();
  }
  return [e](const std::vector<int>& f) {
    check_subset(f, e->X.cols());
    auto buffers = e->acquire();
    long long correct = 0;
    for (std::size_t k = 0; k < e->splits.size(); ++k) {
      const Split& s = e->splits[k];
      e->gather(f, s.train_blocks, buffers->train[k]);
      e->gather(f, {s.test_block}, buffers->test[k]);
      auto model = e->prototype->clone_unfitted();
      model->fit(buffers->train[k], s.y_train, e->num_classes);
      const Eigen::VectorXi p = model->predict(buffers->test[k]);
      correct += (p.array() == s.y_test.array()).count();
    }
    e->release(std::move(buffers));  // not reached on exceptions: the buffers are just freed
    return static_cast<double>(correct) / static_cast<double>(e->test_rows);
  };
}

}  // namespace

SubsetEvaluator cross_validation_evaluator(const Eigen::MatrixXd& X, const Eigen::VectorXi& y,
                                           int num_classes, const Classifier& prototype,
                                           int folds, unsigned long long seed) {
  detail::check_training_set(X, y, num_classes, "cross_validation_evaluator");
  if (folds < 2 || folds > X.rows())
    throw core::OptionError("folds", "must lie in [2, " + std::to_string(X.rows()) + "]");
  // Deal a seeded permutation into the folds; each fold's rows in ascending order.
  std::vector<int> perm(static_cast<std::size_t>(X.rows()));
  for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = static_cast<int>(i);
  detail::Rng(seed).shuffle(perm);
  std::vector<std::vector<int>> rows(static_cast<std::size_t>(folds));
  for (std::size_t i = 0; i < perm.size(); ++i) rows[i % rows.size()].push_back(perm[i]);
  std::vector<int> order;
  auto e = std::make_shared<BlockData>();
  e->start.push_back(0);
  for (auto& r : rows) {
    std::sort(r.begin(), r.end());
    order.insert(order.end(), r.begin(), r.end());
    e->start.push_back(static_cast<Eigen::Index>(order.size()));
  }
  e->X = X(order, Eigen::all);
  e->y = y(order);
  e->num_classes = num_classes;
  e->prototype = prototype.clone_unfitted();
  for (int k = 0; k < folds; ++k) {
    Split s;
    s.test_block = k;
    for (int b = 0; b < folds; ++b)
      if (b != k) s.train_blocks.push_back(b);
    e->splits.push_back(std::move(s));
  }
  return make_evaluator(std::move(e));
}

SubsetEvaluator holdout_evaluator(const Eigen::MatrixXd& X_train, const Eigen::VectorXi& y_train,
                                  const Eigen::MatrixXd& X_val, const Eigen::VectorXi& y_val,
                                  int num_classes, const Classifier& prototype) {
  detail::check_training_set(X_train, y_train, num_classes, "holdout_evaluator (training set)");
  detail::check_training_set(X_val, y_val, num_classes, "holdout_evaluator (validation set)");
  if (X_val.cols() != X_train.cols())
    throw std::invalid_argument("holdout_evaluator: training and validation sets differ in columns");
  auto e = std::make_shared<BlockData>();
  e->X.resize(X_train.rows() + X_val.rows(), X_train.cols());
  e->X << X_train, X_val;
  e->y.resize(e->X.rows());
  e->y << y_train, y_val;
  e->start = {0, X_train.rows(), e->X.rows()};
  e->num_classes = num_classes;
  e->prototype = prototype.clone_unfitted();
  Split s;
  s.train_blocks = {0};
  s.test_block = 1;
  e->splits.push_back(std::move(s));
  return make_evaluator(std::move(e));
}

}  // namespace isense::har
