#include "isense/har/ann.hpp"

#include <chrono>
#include <cmath>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "har/learn_common.hpp"
#include "har/model_io.hpp"

namespace isense::har {
namespace {

inline double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

/// One layer: out[j] = g(w[j]·in + w[j][n_in]) for a row-major n_out × (n_in+1) matrix.
inline void forward_layer(const double* w, const double* in, int n_in, int n_out, double* out) {
  for (int j = 0; j < n_out; ++j, w += n_in + 1) {
    double a = w[n_in];
    for (int i = 0; i < n_in; ++i) a += w[i] * in[i];
    out[j] = sigmoid(a);
  }
}

/// w[j] += rate·delta[j]·[in, 1].
inline void update_layer(double* w, const double* in, const double* delta, double rate, int n_in,
                         int n_out) {
  for (int j = 0; j < n_out; ++j, w += n_in + 1) {
    const double s = rate * delta[j];
    for (int i = 0; i < n_in; ++i) w[i] += s * in[i];
    w[n_in] += s;
  }
}

constexpr int kFormatVersion = 1;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace

const char* to_string(AnnTermination t) {
  switch (t) {
    case AnnTermination::kTargetError: return "target_error";
    case AnnTermination::kMaxEpochs: return "max_epochs";
    case AnnTermination::kNotTrained: break;
  }
  return "not_trained";
}

Ann::Ann(const ClassifierOptions& options) : options_(options) { options_.Validate(); }

std::unique_ptr<Classifier> Ann::clone_unfitted() const { return std::make_unique<Ann>(options_); }

void Ann::check_fitted(const char* what) const {
  if (classes_ == 0) throw std::logic_error(std::string("ann: ") + what + " before fit/load");
}

void Ann::fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) {
  detail::check_training_set(X, y, num_classes, "ann.fit");
  const auto t0 = std::chrono::steady_clock::now();
  const int n = static_cast<int>(X.rows()), d = static_cast<int>(X.cols());
  const int h = options_.ann_hidden, c = num_classes;
  // Contiguous row-major copy: one pattern = d consecutive doubles.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> xs = X;

  detail::Rng rng(options_.seed);
  std::vector<double> w1(static_cast<std::size_t>(h) * (d + 1));
  std::vector<double> w2(static_cast<std::size_t>(c) * (h + 1));
  for (double& w : w1) w = options_.ann_init_max * rng.uniform();
  for (double& w : w2) w = options_.ann_init_max * rng.uniform();

  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  std::vector<double> hid(static_cast<std::size_t>(h)), out(static_cast<std::size_t>(c));
  std::vector<double> d_hid(static_cast<std::size_t>(h)), d_out(static_cast<std::size_t>(c));
  const double rate = options_.ann_learning_rate;

  AnnTrainingSummary s;
  s.termination = AnnTermination::kMaxEpochs;
  while (s.epochs < options_.ann_max_epochs) {
    rng.shuffle(order);
    double sse = 0.0;
    for (const int p : order) {
      const double* x = xs.data() + static_cast<std::ptrdiff_t>(p) * d;
      const int target = y[p];
      forward_layer(w1.data(), x, d, h, hid.data());
      forward_layer(w2.data(), hid.data(), h, c, out.data());
      for (int k = 0; k < c; ++k) {  // output deltas, error of this iteration (Eq. 4.3 term)
        const double e = (k == target ? 1.0 : 0.0) - out[k];
        sse += e * e;
        d_out[k] = e * out[k] * (1.0 - out[k]);
      }
      for (int j = 0; j < h; ++j) {  // hidden deltas with the weights before this update
        double a = 0.0;
        for (int k = 0; k < c; ++k) a += w2[static_cast<std::size_t>(k) * (h + 1) + j] * d_out[k];
        d_hid[j] = a * hid[j] * (1.0 - hid[j]);
      }
      update_layer(w2.data(), hid.data(), d_out.data(), rate, h, c);
      update_layer(w1.data(), x, d_hid.data(), rate, d, h);
    }
    ++s.epochs;
    s.final_error = sse / (2.0 * n);  // Eq. 4.3
    s.epoch_error.push_back(s.final_error);
    if (s.final_error <= options_.ann_target_error) {
      s.termination = AnnTermination::kTargetError;
      break;
    }
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  inputs_ = d;
  hidden_ = h;
  classes_ = c;
  w_hidden_ = std::move(w1);
  w_output_ = std::move(w2);
  summary_ = std::move(s);
}

Eigen::MatrixXd Ann::scores(const Eigen::MatrixXd& X) const {
  check_fitted("scores");
  detail::check_query(X, inputs_, "ann.scores");
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> xs = X;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> o(X.rows(), classes_);
  detail::for_row_blocks(X.rows(), options_.threads, [&](Eigen::Index b, Eigen::Index e) {
    std::vector<double> hid(static_cast<std::size_t>(hidden_));
    for (Eigen::Index r = b; r < e; ++r) {
      forward_layer(w_hidden_.data(), xs.row(r).data(), inputs_, hidden_, hid.data());
      forward_layer(w_output_.data(), hid.data(), hidden_, classes_, o.row(r).data());
    }
  });
  return o;
}

double Ann::target_error(const Eigen::Ref<const Eigen::RowVectorXd>& outputs, int k) {
  double e = 0.0;
  for (Eigen::Index j = 0; j < outputs.size(); ++j) {
    const double d = (j == k ? 1.0 : 0.0) - outputs[j];
    e += d * d;
  }
  return 0.5 * e;
}

int Ann::classify_output(const Eigen::Ref<const Eigen::RowVectorXd>& outputs, double threshold) {
  if (outputs.size() == 0) return -1;
  Eigen::Index k = 0;
  for (Eigen::Index j = 1; j < outputs.size(); ++j)
    if (outputs[j] > outputs[k]) k = j;
  const int label = static_cast<int>(k);
  return target_error(outputs, label) < threshold ? label : -1;
}

Eigen::VectorXi Ann::predict(const Eigen::MatrixXd& X) const {
  const Eigen::MatrixXd o = scores(X);
  Eigen::VectorXi labels(o.rows());
  for (Eigen::Index r = 0; r < o.rows(); ++r)
    labels[r] = classify_output(o.row(r), options_.ann_unclassified);
  return labels;
}

void Ann::save(std::ostream& out) const {
  check_fitted("save");
  detail::ModelWriter w(out, "ann", kFormatVersion);
  w.count("inputs", inputs_);
  w.count("hidden", hidden_);
  w.count("classes", classes_);
  w.matrix("hidden_weights", Eigen::Map<const RowMajor>(w_hidden_.data(), hidden_, inputs_ + 1));
  w.matrix("output_weights", Eigen::Map<const RowMajor>(w_output_.data(), classes_, hidden_ + 1));
  w.finish();
}

void Ann::load(std::istream& in) {
  detail::ModelReader r(in, "ann", kFormatVersion);
  const int d = static_cast<int>(r.count("inputs", 1, 1 << 24));
  const int h = static_cast<int>(r.count("hidden", 1, 1 << 16));
  const int c = static_cast<int>(r.count("classes", 1, 1 << 16));
  const RowMajor w1 = r.matrix("hidden_weights", h, d + 1);
  const RowMajor w2 = r.matrix("output_weights", c, h + 1);
  r.finish();
  if (!w1.allFinite() || !w2.allFinite()) r.fail("non-finite weight");
  inputs_ = d;
  hidden_ = h;
  classes_ = c;
  w_hidden_.assign(w1.data(), w1.data() + w1.size());
  w_output_.assign(w2.data(), w2.data() + w2.size());
  summary_ = {};
}

}  // namespace isense::har
