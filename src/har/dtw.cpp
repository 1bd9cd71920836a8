#include "isense/har/dtw.hpp"

#include <istream>
#include <limits>
#include <ostream>
#include <vector>

#include "har/class_means.hpp"
#include "har/dtw_index.hpp"
#include "har/dtw_kernel.hpp"
#include "har/learn_common.hpp"
#include "har/model_io.hpp"

namespace isense::har {
namespace {

constexpr int kModelVersion = 1;
constexpr double kNoAbandon = std::numeric_limits<double>::infinity();

/// Row r of X as a contiguous sequence.
std::vector<double> row_of(const Eigen::MatrixXd& X, Eigen::Index r) {
  std::vector<double> s(static_cast<std::size_t>(X.cols()));
  for (Eigen::Index i = 0; i < X.cols(); ++i) s[std::size_t(i)] = X(r, i);
  return s;
}

}  // namespace

// ---- DTW₁ ----------------------------------------------------------------------------

Dtw1::Dtw1(const ClassifierOptions& options) : options_(options) { options_.Validate(); }

void Dtw1::fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) {
  detail::check_training_set(X, y, num_classes, "dtw1");
  detail::ClassMeans m = detail::class_means(X, y, num_classes);
  means_ = std::move(m.means);
  counts_ = std::move(m.counts);
}

Eigen::MatrixXd Dtw1::scores(const Eigen::MatrixXd& X) const {
  detail::check_query(X, num_features(), "dtw1");
  const int n = num_features();
  std::vector<std::vector<double>> means;
  for (int c = 0; c < num_classes(); ++c) means.push_back(row_of(means_, c));
  Eigen::MatrixXd s(X.rows(), num_classes());
  detail::for_row_blocks(X.rows(), options_.threads, [&](Eigen::Index begin, Eigen::Index end) {
    for (Eigen::Index i = begin; i < end; ++i) {
      const std::vector<double> q = row_of(X, i);
      for (int c = 0; c < num_classes(); ++c)
        s(i, c) = counts_[c] > 0 ? -dtw_distance(q.data(), means[std::size_t(c)].data(), n,
                                                 options_.dtw_window, kNoAbandon)
                                 : detail::kAbsentClassScore;
    }
  }, 16);
  return s;
}

void Dtw1::save(std::ostream& out) const {
  detail::save_class_means(out, "dtw1", kModelVersion, {means_, counts_});
}

void Dtw1::load(std::istream& in) {
  detail::ClassMeans m = detail::load_class_means(in, "dtw1", kModelVersion);
  means_ = std::move(m.means);
  counts_ = std::move(m.counts);
}

std::unique_ptr<Classifier> Dtw1::clone_unfitted() const {
  return std::make_unique<Dtw1>(options_);
}

// ---- DTW₂ ----------------------------------------------------------------------------

Dtw2::Dtw2(const ClassifierOptions& options) : options_(options) { options_.Validate(); }
Dtw2::~Dtw2() = default;

void Dtw2::fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) {
  detail::check_training_set(X, y, num_classes, "dtw2");
  train_ = X;
  labels_ = y;
  num_classes_ = num_classes;
  build_index();
}

void Dtw2::build_index() {
  index_ = std::make_unique<DtwIndex>(train_, labels_, num_classes_, options_.dtw_window);
}

Dtw2::Nearest Dtw2::nearest(const Eigen::MatrixXd& X) const {
  detail::check_query(X, num_features(), "dtw2");
  Nearest out{Eigen::VectorXi(X.rows()), Eigen::VectorXd(X.rows())};
  detail::for_row_blocks(X.rows(), options_.threads, [&](Eigen::Index begin, Eigen::Index end) {
    for (Eigen::Index i = begin; i < end; ++i) {
      const std::vector<double> q = row_of(X, i);
      index_->search(q.data(), false, &out.distance[i], &out.index[i]);
    }
  }, 4);
  return out;
}

Eigen::VectorXi Dtw2::predict(const Eigen::MatrixXd& X) const {
  const Nearest nb = nearest(X);
  Eigen::VectorXi out(X.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i) out[i] = labels_[nb.index[i]];
  return out;
}

Eigen::MatrixXd Dtw2::scores(const Eigen::MatrixXd& X) const {
  detail::check_query(X, num_features(), "dtw2");
  Eigen::MatrixXd s(X.rows(), num_classes_);
  detail::for_row_blocks(X.rows(), options_.threads, [&](Eigen::Index begin, Eigen::Index end) {
    std::vector<double> best(static_cast<std::size_t>(num_classes_));
    std::vector<int> arg(static_cast<std::size_t>(num_classes_));
    for (Eigen::Index i = begin; i < end; ++i) {
      const std::vector<double> q = row_of(X, i);
      index_->search(q.data(), true, best.data(), arg.data());
      for (int c = 0; c < num_classes_; ++c)
        s(i, c) = arg[std::size_t(c)] >= 0 ? -best[std::size_t(c)] : detail::kAbsentClassScore;
    }
  }, 4);
  return s;
}

void Dtw2::save(std::ostream& out) const {
  detail::save_labelled_vectors(out, "dtw2", kModelVersion, {num_classes_, labels_, train_});
}

void Dtw2::load(std::istream& in) {
  detail::LabelledVectors v = detail::load_labelled_vectors(in, "dtw2", kModelVersion);
  num_classes_ = v.num_classes;
  labels_ = std::move(v.labels);
  train_ = std::move(v.vectors);
  build_index();
}

std::unique_ptr<Classifier> Dtw2::clone_unfitted() const {
  return std::make_unique<Dtw2>(options_);
}

}  // namespace isense::har
