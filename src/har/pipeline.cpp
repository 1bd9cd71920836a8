#include "isense/har/pipeline.hpp"

#include <charconv>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "isense/core/error.hpp"
#include "isense/har/feature_selection.hpp"
#include "isense/har/model_io.hpp"

namespace isense::har {

ReduceSpec ReduceSpec::parse(const std::string& text) {
  ReduceSpec spec;
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  if (kind == "none") {
    if (colon != std::string::npos) throw std::invalid_argument("--reduce none takes no size");
    spec.kind = Kind::None;
    spec.dim = 0;
    return spec;
  }
  if (kind == "pca") spec.kind = Kind::Pca, spec.dim = 30;
  else if (kind == "sffs") spec.kind = Kind::Sffs, spec.dim = 10;
  else if (kind == "sbfs") spec.kind = Kind::Sbfs, spec.dim = 10;
  else throw std::invalid_argument("unknown reduction '" + text + "' (none, pca:N, sffs:N, sbfs:N)");
  if (colon != std::string::npos) {
    const std::string n = text.substr(colon + 1);
    int v = 0;
    const auto [p, ec] = std::from_chars(n.data(), n.data() + n.size(), v);
    if (ec != std::errc() || p != n.data() + n.size() || v < 1)
      throw std::invalid_argument("reduction size must be a positive integer: '" + text + "'");
    spec.dim = v;
  }
  return spec;
}

std::string ReduceSpec::str() const {
  switch (kind) {
    case Kind::None: return "none";
    case Kind::Pca: return "pca:" + std::to_string(dim);
    case Kind::Sffs: return "sffs:" + std::to_string(dim);
    case Kind::Sbfs: return "sbfs:" + std::to_string(dim);
  }
  return "?";
}

void FeaturePipeline::fit(const Eigen::MatrixXd& raw, const Eigen::VectorXi& labels, int num_classes,
                          const Classifier* prototype) {
  if (raw.rows() < 2 || raw.cols() < 1) throw std::invalid_argument("FeaturePipeline: need >= 2 rows");
  if (!raw.allFinite()) throw std::invalid_argument("FeaturePipeline: non-finite feature value");
  input_scaler_.fit(raw);
  const Eigen::MatrixXd normalized = input_scaler_.transform(raw);
  selected_.clear();
  selection_accuracy_.clear();
  const auto& spec = options_.reduce;
  if (spec.kind == ReduceSpec::Kind::Pca) {
    if (spec.dim > raw.cols()) throw std::invalid_argument("PCA dimension exceeds the feature count");
    pca_.fit(normalized, spec.dim);
  } else if (spec.kind == ReduceSpec::Kind::Sffs || spec.kind == ReduceSpec::Kind::Sbfs) {
    if (!prototype || labels.size() != raw.rows())
      throw std::invalid_argument("FeaturePipeline: feature selection needs labels and a classifier");
    SelectionOptions sel;
    sel.max_features = spec.dim;
    sel.folds = options_.selection_folds;
    sel.seed = options_.seed;
    sel.threads = options_.threads;
    const SelectionResult r = spec.kind == ReduceSpec::Kind::Sffs
                                  ? sequential_forward_selection(normalized, labels, num_classes, *prototype, sel)
                                  : sequential_backward_selection(normalized, labels, num_classes, *prototype, sel);
    selected_ = r.selected;
    selection_accuracy_ = r.accuracy;
  }
  if (options_.rescale_reduced && spec.kind != ReduceSpec::Kind::None) output_scaler_.fit(reduce(normalized));
}

Eigen::MatrixXd FeaturePipeline::reduce(const Eigen::MatrixXd& normalized) const {
  switch (options_.reduce.kind) {
    case ReduceSpec::Kind::None: return normalized;
    case ReduceSpec::Kind::Pca: return pca_.transform(normalized);
    default: {
      Eigen::MatrixXd out(normalized.rows(), static_cast<Eigen::Index>(selected_.size()));
      for (std::size_t j = 0; j < selected_.size(); ++j)
        out.col(static_cast<Eigen::Index>(j)) = normalized.col(selected_[j]);
      return out;
    }
  }
}

Eigen::MatrixXd FeaturePipeline::transform(const Eigen::MatrixXd& raw) const {
  if (raw.cols() != input_dim())
    throw std::invalid_argument("FeaturePipeline: expected " + std::to_string(input_dim()) + " features, got " +
                                std::to_string(raw.cols()));
  Eigen::MatrixXd reduced = reduce(input_scaler_.transform(raw));
  if (options_.rescale_reduced && options_.reduce.kind != ReduceSpec::Kind::None)
    reduced = output_scaler_.transform(reduced);
  return reduced;
}

int FeaturePipeline::output_dim() const {
  switch (options_.reduce.kind) {
    case ReduceSpec::Kind::None: return input_dim();
    case ReduceSpec::Kind::Pca: return static_cast<int>(pca_.components.cols());
    default: return static_cast<int>(selected_.size());
  }
}

}  // namespace isense::har
