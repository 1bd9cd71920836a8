#include "isense/har/svm.hpp"

#include <libsvm/svm.h>

#include <chrono>
#include <istream>
#include <limits>
#include <mutex>
#include <ostream>
#include <stdexcept>

#include "har/learn_common.hpp"
#include "har/model_io.hpp"
#include "har/libsvm_model.hpp"

namespace isense::har {

/// One-vs-rest: binary[k] (+sign[k]) for each class, empty when the class had no data.
/// One-vs-one: multi, LIBSVM labels = class indices.
struct Svm::Models {
  std::vector<detail::LibsvmModel> binary;
  std::vector<double> sign;
  std::vector<char> present;
  detail::LibsvmModel multi;
};

namespace {

constexpr int kFormatVersion = 1;
constexpr double kCacheMb = 100.0;  // LIBSVM's default kernel cache per problem

void silence_libsvm() {
  static std::once_flag once;
  std::call_once(once, [] { svm_set_print_string_function([](const char*) {}); });
}

svm_parameter make_parameter(const ClassifierOptions& o) {
  svm_parameter p{};
  p.svm_type = C_SVC;
  p.kernel_type = RBF;
  p.degree = 3;
  p.gamma = o.svm_gamma;  // exp(−γ|x−y|²), Sec. 4.4.2.6
  p.coef0 = 0.0;
  p.cache_size = kCacheMb;
  p.eps = 1e-3;  // LIBSVM defaults from here on
  p.C = o.svm_c;
  p.nu = 0.5;
  p.p = 0.1;
  p.shrinking = 1;
  p.probability = 0;
  return p;
}

/// The training set as LIBSVM nodes; `ptr` points into `nodes`, which must outlive every
/// svm_train call on it (the trained model is deep-copied before the problem goes away).
struct NodeMatrix {
  std::vector<svm_node> nodes;
  std::vector<svm_node*> ptr;
  explicit NodeMatrix(const Eigen::MatrixXd& X) {
    const auto n = static_cast<std::size_t>(X.rows()), w = static_cast<std::size_t>(X.cols()) + 1;
    nodes.resize(n * w);
    ptr.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      svm_node* row = nodes.data() + i * w;
      for (std::size_t j = 0; j + 1 < w; ++j)
        row[j] = {static_cast<int>(j) + 1, X(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j))};
      row[w - 1] = {-1, 0.0};
      ptr[i] = row;
    }
  }
};

detail::LibsvmModel train(NodeMatrix& data, std::vector<double>& labels, const svm_parameter& param) {
  svm_problem prob{static_cast<int>(labels.size()), labels.data(), data.ptr.data()};
  if (const char* err = svm_check_parameter(&prob, &param)) throw std::invalid_argument(std::string("svm: ") + err);
  svm_model* m = svm_train(&prob, &param);
  if (m == nullptr) throw std::runtime_error("svm: svm_train failed");
  detail::LibsvmModel copy(*m);
  svm_free_and_destroy_model(&m);  // free_sv = 0: frees the model's arrays, not our nodes
  return copy;
}

}  // namespace

Svm::Svm(const ClassifierOptions& options) : options_(options) { options_.Validate(); }
Svm::~Svm() = default;
Svm::Svm(Svm&&) noexcept = default;
Svm& Svm::operator=(Svm&&) noexcept = default;

std::unique_ptr<Classifier> Svm::clone_unfitted() const { return std::make_unique<Svm>(options_); }

void Svm::fit(const Eigen::MatrixXd& X, const Eigen::VectorXi& y, int num_classes) {
  detail::check_training_set(X, y, num_classes, "svm.fit");
  if (detail::distinct_labels(y, num_classes) < 2)
    throw std::invalid_argument("svm.fit: the training set must hold at least two classes");
  const auto t0 = std::chrono::steady_clock::now();
  silence_libsvm();
  const svm_parameter param = make_parameter(options_);
  NodeMatrix data(X);
  auto models = std::make_unique<Models>();
  SvmTrainingSummary s;
  s.one_vs_one = options_.svm_one_vs_one;
  if (options_.svm_one_vs_one) {
    std::vector<double> labels(y.data(), y.data() + y.size());
    models->multi = train(data, labels, param);
    s.support_vectors.push_back(models->multi.num_sv());
  } else {
    const auto c = static_cast<std::size_t>(num_classes);
    models->binary.resize(c);
    models->sign.assign(c, 1.0);
    models->present.assign(c, 0);
    for (Eigen::Index i = 0; i < y.size(); ++i) models->present[static_cast<std::size_t>(y[i])] = 1;
    // The c problems share the (read-only) nodes; svm_train is reentrant per problem.
    core::parallel_for(c, [&](std::size_t k) {
      if (!models->present[k]) return;
      std::vector<double> labels(static_cast<std::size_t>(y.size()));
      for (Eigen::Index i = 0; i < y.size(); ++i)
        labels[static_cast<std::size_t>(i)] = y[i] == static_cast<int>(k) ? 1.0 : -1.0;
      models->binary[k] = train(data, labels, param);
      // Decision values are for labels[0] vs labels[1], in order of first appearance.
      models->sign[k] = models->binary[k].labels()[0] == 1 ? 1.0 : -1.0;
    }, options_.threads);
    for (std::size_t k = 0; k < c; ++k) s.support_vectors.push_back(models->present[k] ? models->binary[k].num_sv() : 0);
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  classes_ = num_classes;
  features_ = static_cast<int>(X.cols());
  one_vs_one_ = options_.svm_one_vs_one;
  models_ = std::move(models);
  summary_ = std::move(s);
}

Eigen::MatrixXd Svm::scores(const Eigen::MatrixXd& X) const {
  if (!models_) throw std::logic_error("svm: scores before fit/load");
  detail::check_query(X, features_, "svm.scores");
  Eigen::MatrixXd out(X.rows(), classes_);
  detail::for_row_blocks(X.rows(), options_.threads, [&](Eigen::Index b, Eigen::Index e) {
    std::vector<svm_node> x;
    std::vector<double> dec;
    for (Eigen::Index r = b; r < e; ++r) {
      detail::to_nodes(X.row(r), x);
      if (one_vs_one_) {
        const auto& m = models_->multi;
        const auto& lab = m.labels();
        dec.resize(static_cast<std::size_t>(m.nr_class()) * (m.nr_class() - 1) / 2);
        svm_predict_values(m.view(), x.data(), dec.data());
        out.row(r).setZero();
        std::size_t p = 0;  // LIBSVM's pair order and vote rule
        for (std::size_t i = 0; i < lab.size(); ++i)
          for (std::size_t j = i + 1; j < lab.size(); ++j, ++p) out(r, dec[p] > 0 ? lab[i] : lab[j]) += 1.0;
      } else {
        for (int k = 0; k < classes_; ++k) {
          const auto kk = static_cast<std::size_t>(k);
          double v = std::numeric_limits<double>::lowest();  // as the other classifiers
          if (models_->present[kk]) {
            svm_predict_values(models_->binary[kk].view(), x.data(), &v);
            v *= models_->sign[kk];
          }
          out(r, k) = v;
        }
      }
    }
  }, 16);
  return out;
}

Eigen::VectorXi Svm::predict(const Eigen::MatrixXd& X) const {
  if (!models_) throw std::logic_error("svm: predict before fit/load");
  if (!one_vs_one_) return Classifier::predict(X);
  detail::check_query(X, features_, "svm.predict");
  Eigen::VectorXi labels(X.rows());
  detail::for_row_blocks(X.rows(), options_.threads, [&](Eigen::Index b, Eigen::Index e) {
    std::vector<svm_node> x;
    for (Eigen::Index r = b; r < e; ++r) {
      detail::to_nodes(X.row(r), x);
      labels[r] = static_cast<int>(svm_predict(models_->multi.view(), x.data()));
    }
  }, 16);
  return labels;
}

void Svm::save(std::ostream& out) const {
  if (!models_) throw std::logic_error("svm: save before fit/load");
  detail::ModelWriter w(out, "svm", kFormatVersion);
  w.count("one_vs_one", one_vs_one_ ? 1 : 0);
  w.count("classes", classes_);
  w.count("features", features_);
  if (one_vs_one_) {
    models_->multi.write(out, features_);
  } else {
    Eigen::VectorXi present(classes_);
    Eigen::RowVectorXd sign(classes_);
    for (int k = 0; k < classes_; ++k) {
      present[k] = models_->present[static_cast<std::size_t>(k)];
      sign[k] = models_->sign[static_cast<std::size_t>(k)];
    }
    w.ints("present", present);
    w.matrix("sign", sign);
    for (int k = 0; k < classes_; ++k)
      if (present[k]) models_->binary[static_cast<std::size_t>(k)].write(out, features_);
  }
  w.finish();
}

void Svm::load(std::istream& in) {
  detail::ModelReader r(in, "svm", kFormatVersion);
  const bool ovo = r.count("one_vs_one", 0, 1) == 1;
  const int c = static_cast<int>(r.count("classes", 2, 1 << 16));
  const int d = static_cast<int>(r.count("features", 1, 1 << 24));
  auto models = std::make_unique<Models>();
  if (ovo) {
    models->multi.read(in, 0, c - 1, d);
  } else {
    const Eigen::VectorXi present = r.ints("present", c, 0, 1);
    const Eigen::MatrixXd sign = r.matrix("sign", 1, c);
    models->binary.resize(static_cast<std::size_t>(c));
    for (int k = 0; k < c; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      models->present.push_back(static_cast<char>(present[k]));
      models->sign.push_back(sign(0, k));
      if (sign(0, k) != 1.0 && sign(0, k) != -1.0) r.fail("sign must be 1 or -1");
      if (!present[k]) continue;
      models->binary[kk].read(in, -1, 1, d);
      const auto& lab = models->binary[kk].labels();
      if (lab.size() != 2 || lab[0] * lab[1] != -1) r.fail("a binary problem needs labels 1 and -1");
    }
  }
  r.finish();
  classes_ = c;
  features_ = d;
  one_vs_one_ = ovo;
  models_ = std::move(models);
  summary_ = {};
  summary_.one_vs_one = ovo;
}

}  // namespace isense::har
