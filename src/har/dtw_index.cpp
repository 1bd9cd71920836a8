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

/// For each x of sorted `a`, the distance to its nearest value in sorted `b`; written to
/// out[perm[t]] (perm = nullptr: out[t]). Returns the sum.
double nearest_values(const double* a, const int* perm, const double* b, int n, double* out) {
  double sum = 0.0;
  int j = 0;
  for (int t = 0; t < n; ++t) {
    const double x = a[t];
    while (j + 1 < n && b[j + 1] <= x) ++j;
    double d = std::abs(x - b[j]);
    if (j + 1 < n) d = std::min(d, b[j + 1] - x);
    if (out) out[perm ? perm[t] : t] = d;
    sum += d;
  }
  return sum;
}

}  // namespace

/// Per-query data and scratch (one per thread): the query's envelope and sorted values,
/// and the batch of candidates waiting for the lane-parallel DP with their row tails.
struct DtwIndex::Query {
  Query(const double* q_, int n)
      : q(q_), upper(std::size_t(n)), lower(std::size_t(n)), sorted(q_, q_ + n),
        perm(std::size_t(n)), row_lb(std::size_t(n)),
        tails(std::size_t(n) * detail::kDtwLanes) {}
  const double* q;
  std::vector<double> upper, lower, sorted;
  std::vector<int> perm;
  std::vector<double> row_lb;
  std::vector<double> tails;  ///< n × kDtwLanes: lane l's tail[i] at i·kDtwLanes + l
  int pending[detail::kDtwLanes] = {};
  int count = 0;
};

DtwIndex::DtwIndex(const Eigen::MatrixXd& X, const Eigen::VectorXi& labels, int num_classes,
                   int window)
    : n_(static_cast<int>(X.cols())), w_(detail::dtw_band(n_, window)),
      num_classes_(num_classes), size_(static_cast<int>(X.rows())),
      seq_(std::size_t(size_) * std::size_t(n_)), upper_(seq_.size()), lower_(seq_.size()),
      sorted_(seq_.size()), label_(labels.data(), labels.data() + labels.size()) {
  for (int j = 0; j < size_; ++j) {
    double* s = &seq_[std::size_t(j) * std::size_t(n_)];
    for (int i = 0; i < n_; ++i) s[i] = X(j, i);
    detail::dtw_envelope(s, n_, w_, &upper_[std::size_t(j) * n_], &lower_[std::size_t(j) * n_]);
    double* o = &sorted_[std::size_t(j) * std::size_t(n_)];
    std::copy(s, s + n_, o);
    std::sort(o, o + n_);
  }
}

double DtwIndex::threshold(const double* best, int j, bool per_class) const {
  // Bounds and DTW are sums of ≤ n nonnegative terms whose rounding differs, so the
  // threshold is widened by a relative 4(n + 4)ε: pruning never drops a candidate whose
  // computed distance would tie or win.
  const double slack = 1.0 + 4.0 * (n_ + 4) * std::numeric_limits<double>::epsilon();
  return best[per_class ? label_[std::size_t(j)] : 0] * slack;
}

// The cascade, cheapest first; a candidate is dropped when a lower bound exceeds its
// group's best distance so far, else it joins the batch for the DP.
void DtwIndex::consider(Query& q, int j, bool per_class, double* best, int* arg) const {
  const double thr = threshold(best, j, per_class);
  const double* s = seq(j);
  if (detail::lb_kim(q.q, s, n_, w_) > thr) return;
  if (detail::lb_keogh(s, q.upper.data(), q.lower.data(), n_) > thr) return;  // columns
  const std::size_t off = std::size_t(j) * std::size_t(n_);
  // Rows: q_i is matched within its band, so it pays at least the distance to s's band
  // envelope and at least the distance to the nearest value of s.
  nearest_values(q.sorted.data(), q.perm.data(), &sorted_[off], n_, q.row_lb.data());
  double rows = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double env = std::max({q.q[i] - upper_[off + i], lower_[off + i] - q.q[i], 0.0});
    q.row_lb[std::size_t(i)] = std::max(q.row_lb[std::size_t(i)], env);
    rows += q.row_lb[std::size_t(i)];
  }
  if (rows > thr) return;
  double acc = 0.0;
  for (int i = n_ - 1; i >= 0; --i) {
    q.tails[std::size_t(i) * detail::kDtwLanes + std::size_t(q.count)] = acc;
    acc += q.row_lb[std::size_t(i)];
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
    if (!used)
      for (int i = 0; i < n_; ++i) q.tails[std::size_t(i) * detail::kDtwLanes + std::size_t(l)] = 0.0;
  }
  detail::dtw_kernel_batch(q.q, b, n_, w_, abandon, q.tails.data(), d);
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
  detail::dtw_envelope(qp, n_, w_, q.upper.data(), q.lower.data());
  std::iota(q.perm.begin(), q.perm.end(), 0);
  std::sort(q.perm.begin(), q.perm.end(), [&](int a, int b) { return qp[a] < qp[b]; });
  for (int t = 0; t < n_; ++t) q.sorted[std::size_t(t)] = qp[q.perm[std::size_t(t)]];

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
