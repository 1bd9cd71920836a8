#include "har/dtw_index.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>

#include "har/dtw_kernel.hpp"

namespace isense::har {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kSeeds = 8;  ///< smallest-L1 candidates evaluated first (L1 ≥ DTW)

}  // namespace

/// Per-query data and scratch (one per thread): the query's envelope and the batch of
/// candidates waiting for the lane-parallel DP.
struct DtwIndex::Query {
  Query(const double* q_, int n) : q(q_), upper(std::size_t(n)), lower(std::size_t(n)) {}
  const double* q;
  std::vector<double> upper, lower;
  int pending[detail::kDtwLanes] = {};
  int count = 0;
};

DtwIndex::DtwIndex(const Eigen::MatrixXd& X, const Eigen::VectorXi& labels, int num_classes,
                   int window)
    : n_(static_cast<int>(X.cols())), w_(detail::dtw_band(n_, window)),
      num_classes_(num_classes), size_(static_cast<int>(X.rows())),
      seq_(std::size_t(size_) * std::size_t(n_)),
      label_(labels.data(), labels.data() + labels.size()) {
  if (banded()) {
    upper_.resize(seq_.size());
    lower_.resize(seq_.size());
  }
  for (int j = 0; j < size_; ++j) {
    const std::size_t off = std::size_t(j) * std::size_t(n_);
    for (int i = 0; i < n_; ++i) seq_[off + std::size_t(i)] = X(j, i);
    if (banded()) detail::dtw_envelope(&seq_[off], n_, w_, &upper_[off], &lower_[off]);
  }
}

double DtwIndex::threshold(const double* best, int j, bool per_class) const {
  // Bounds and DTW are sums of ≤ n nonnegative terms whose rounding differs, so the
  // threshold is widened by a relative 4(n + 4)ε: pruning never drops a candidate whose
  // computed distance would tie or win.
  const double slack = 1.0 + 4.0 * (n_ + 4) * std::numeric_limits<double>::epsilon();
  return best[per_class ? label_[std::size_t(j)] : 0] * slack;
}

// The cascade: a candidate is dropped when a lower bound exceeds its group's best distance
// so far, else it joins the batch for the DP. LB_Keogh is used only with a band: without
// one the envelopes are the sequences' ranges, and on features scaled to [0, 1] the bound
// is almost always 0 (measured: it pruned nothing and cost 7% of the search).
void DtwIndex::consider(Query& q, int j, bool per_class, double* best, int* arg) const {
  const double thr = threshold(best, j, per_class);
  const double* s = seq(j);
  if (detail::lb_kim(q.q, s, n_, w_) > thr) return;
  if (banded()) {
    const std::size_t off = std::size_t(j) * std::size_t(n_);
    if (detail::lb_keogh(s, q.upper.data(), q.lower.data(), n_) > thr) return;
    if (detail::lb_keogh(q.q, &upper_[off], &lower_[off], n_) > thr) return;
  }
  q.pending[q.count++] = j;
  if (q.count == detail::kDtwLanes) flush(q, per_class, best, arg);
}

void DtwIndex::flush(Query& q, bool per_class, double* best, int* arg) const {
  if (q.count == 0) return;
  const double* b[detail::kDtwLanes];
  double abandon[detail::kDtwLanes], d[detail::kDtwLanes];
  for (int l = 0; l < detail::kDtwLanes; ++l) {
    const bool used = l < q.count;
    b[l] = seq(q.pending[used ? l : 0]);
    abandon[l] = used ? threshold(best, q.pending[l], per_class) : -1.0;  // −1: dies at once
  }
  detail::dtw_kernel_batch(q.q, b, n_, w_, abandon, d);
  for (int l = 0; l < q.count; ++l) {
    if (d[l] == kInf) continue;  // abandoned: cannot beat the threshold
    const int j = q.pending[l];
    const int g = per_class ? label_[std::size_t(j)] : 0;
    const int a = arg[g];
    const bool wins = a < 0 || d[l] < best[g] ||
                      (d[l] == best[g] &&
                       (per_class ? j < a : label_[std::size_t(j)] < label_[std::size_t(a)]));
    if (wins) {
      best[g] = d[l];
      arg[g] = j;
    }
  }
  q.count = 0;
}

void DtwIndex::search(const double* qp, bool per_class, double* best, int* arg) const {
  const int groups = per_class ? num_classes_ : 1;
  std::fill(best, best + groups, kInf);
  std::fill(arg, arg + groups, -1);
  Query q(qp, n_);
  if (banded()) detail::dtw_envelope(qp, n_, w_, q.upper.data(), q.lower.data());

  // Seeds: the candidates nearest in L1 (an upper bound on DTW) make the thresholds small
  // before the full pass.
  std::vector<double> l1(static_cast<std::size_t>(size_));
  for (int j = 0; j < size_; ++j) {
    const double* s = seq(j);
    double d = 0.0;
    for (int i = 0; i < n_; ++i) d += std::abs(qp[i] - s[i]);
    l1[std::size_t(j)] = d;
  }
  std::vector<int> seeds;
  if (per_class) {
    std::vector<int> nearest(static_cast<std::size_t>(num_classes_), -1);
    for (int j = 0; j < size_; ++j) {
      int& k = nearest[std::size_t(label_[std::size_t(j)])];
      if (k < 0 || l1[std::size_t(j)] < l1[std::size_t(k)]) k = j;
    }
    for (int k : nearest)
      if (k >= 0) seeds.push_back(k);
  } else {
    seeds.resize(std::size_t(size_));
    std::iota(seeds.begin(), seeds.end(), 0);
    const auto m = std::min<std::ptrdiff_t>(kSeeds, size_);
    std::partial_sort(seeds.begin(), seeds.begin() + m, seeds.end(), [&](int a, int b) {
      return l1[std::size_t(a)] < l1[std::size_t(b)];
    });
    seeds.resize(std::size_t(m));
  }
  std::vector<char> seen(static_cast<std::size_t>(size_), 0);
  for (int j : seeds) {
    seen[std::size_t(j)] = 1;
    consider(q, j, per_class, best, arg);
  }
  flush(q, per_class, best, arg);
  for (int j = 0; j < size_; ++j)
    if (!seen[std::size_t(j)]) consider(q, j, per_class, best, arg);
  flush(q, per_class, best, arg);
}

}  // namespace isense::har
