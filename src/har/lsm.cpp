#include "isense/har/lsm.hpp"

#include <istream>
#include <limits>
#include <ostream>

#include "har/class_means.hpp"
#include "har/learn_common.hpp"
#include "har/model_io.hpp"

namespace isense::har {

namespace {
constexpr int kModelVersion = 1;
}

Lsm::Lsm(const ClassifierOptions& options) : options_(options) { options_.Validate(); }

void Lsm::fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) {
  detail::check_training_set(X, y, num_classes, "lsm");
  detail::ClassMeans m = detail::class_means(X, y, num_classes);
  means_ = std::move(m.means);
  counts_ = std::move(m.counts);
}

Eigen::MatrixXd Lsm::scores(const Eigen::MatrixXd& X) const {
  detail::check_query(X, num_features(), "lsm");
  const int c = num_classes();
  Eigen::MatrixXd s(X.rows(), c);
  detail::for_row_blocks(X.rows(), options_.threads, [&](Eigen::Index begin, Eigen::Index end) {
    for (Eigen::Index i = begin; i < end; ++i)
      for (int k = 0; k < c; ++k)
        s(i, k) = counts_[k] > 0 ? -(X.row(i) - means_.row(k)).squaredNorm()  // Eq. 4.2
                                 : detail::kAbsentClassScore;
  });
  return s;
}

void Lsm::save(std::ostream& out) const {
  detail::save_class_means(out, "lsm", kModelVersion, {means_, counts_});
}

void Lsm::load(std::istream& in) {
  detail::ClassMeans m = detail::load_class_means(in, "lsm", kModelVersion);
  means_ = std::move(m.means);
  counts_ = std::move(m.counts);
}

std::unique_ptr<Classifier> Lsm::clone_unfitted() const { return std::make_unique<Lsm>(options_); }

}  // namespace isense::har
