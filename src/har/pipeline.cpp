#include "isense/har/pipeline.hpp"

#include <charconv>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "isense/core/error.hpp"
#include "isense/har/feature_selection.hpp"
#include "model_io.hpp"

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

Scaling parse_scaling(const std::string& name) {
  if (name == "minmax") return Scaling::MinMax;
  if (name == "zscore") return Scaling::ZScore;
  throw std::invalid_argument("unknown scaling '" + name + "' (minmax, zscore)");
}

std::string scaling_name(Scaling scaling) { return scaling == Scaling::MinMax ? "minmax" : "zscore"; }

void FeaturePipeline::fit(const Eigen::MatrixXd& raw, const Eigen::VectorXi& labels, int num_classes,
                          const Classifier* prototype) {
  if (raw.rows() < 2 || raw.cols() < 1) throw std::invalid_argument("FeaturePipeline: need >= 2 rows");
  if (!raw.allFinite()) throw std::invalid_argument("FeaturePipeline: non-finite feature value");
  if (options_.scaling == Scaling::ZScore) input_scaler_.fit_zscore(raw);
  else input_scaler_.fit(raw);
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
    if (spec.dim > raw.cols()) throw std::invalid_argument("selection size exceeds the feature count");
    SelectionOptions sel;
    sel.direction = spec.kind == ReduceSpec::Kind::Sffs ? SelectionDirection::kForward : SelectionDirection::kBackward;
    sel.target_size = spec.dim;
    sel.folds = options_.selection_folds;
    sel.seed = options_.seed;
    sel.threads = options_.threads;
    const auto evaluator =
        cross_validation_evaluator(normalized, labels, num_classes, *prototype, options_.selection_folds, options_.seed);
    const SelectionResult r = select_features(static_cast<int>(raw.cols()), evaluator, sel);
    selected_ = r.selected;
    for (const auto& step : r.steps) selection_accuracy_.push_back(step.accuracy);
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

namespace {
constexpr int kPipelineVersion = 2;  // 2: the scaling record
}

void FeaturePipeline::save(std::ostream& out) const {
  detail::ModelWriter w(out, "feature-pipeline", kPipelineVersion);
  w.count("scaling", static_cast<long long>(options_.scaling));
  w.count("kind", static_cast<long long>(options_.reduce.kind));
  w.count("dim", options_.reduce.dim);
  w.count("rescale", options_.rescale_reduced ? 1 : 0);
  w.count("input-dim", input_scaler_.min.size());
  w.matrix("input-min", input_scaler_.min);
  w.matrix("input-range", input_scaler_.range);
  if (options_.reduce.kind == ReduceSpec::Kind::Pca) pca_.save(out);
  if (options_.reduce.kind == ReduceSpec::Kind::Sffs || options_.reduce.kind == ReduceSpec::Kind::Sbfs) {
    w.count("selected", static_cast<long long>(selected_.size()));
    w.ints("columns", Eigen::Map<const Eigen::VectorXi>(selected_.data(), static_cast<Eigen::Index>(selected_.size())));
  }
  if (options_.rescale_reduced && options_.reduce.kind != ReduceSpec::Kind::None) {
    w.count("output-dim", output_scaler_.min.size());
    w.matrix("output-min", output_scaler_.min);
    w.matrix("output-range", output_scaler_.range);
  }
  w.finish();
}

void FeaturePipeline::load(std::istream& in) {
  detail::ModelReader r(in, "feature-pipeline", kPipelineVersion);
  options_.scaling = static_cast<Scaling>(r.count("scaling", 0, 1));
  options_.reduce.kind = static_cast<ReduceSpec::Kind>(r.count("kind", 0, 3));
  options_.reduce.dim = static_cast<int>(r.count("dim", 0, 1 << 20));
  options_.rescale_reduced = r.count("rescale", 0, 1) == 1;
  const auto d_in = r.count("input-dim", 1, 1 << 20);
  input_scaler_.min = r.matrix("input-min", 1, d_in).row(0);
  input_scaler_.range = r.matrix("input-range", 1, d_in).row(0);
  selected_.clear();
  if (options_.reduce.kind == ReduceSpec::Kind::Pca) {
    pca_.load(in);
    if (pca_.mean.size() != input_scaler_.min.size()) r.fail("PCA input dimension differs from the scaler's");
  }
  if (options_.reduce.kind == ReduceSpec::Kind::Sffs || options_.reduce.kind == ReduceSpec::Kind::Sbfs) {
    const auto n = r.count("selected", 1, input_scaler_.min.size());
    const Eigen::VectorXi cols = r.ints("columns", n, 0, static_cast<int>(input_scaler_.min.size()) - 1);
    selected_.assign(cols.data(), cols.data() + cols.size());
  }
  if (options_.rescale_reduced && options_.reduce.kind != ReduceSpec::Kind::None) {
    const auto d = r.count("output-dim", 1, 1 << 20);
    if (d != output_dim()) r.fail("output dimension differs from the reduction's");
    output_scaler_.min = r.matrix("output-min", 1, d).row(0);
    output_scaler_.range = r.matrix("output-range", 1, d).row(0);
  }
  r.finish();
}

int FeaturePipeline::output_dim() const {
  switch (options_.reduce.kind) {
    case ReduceSpec::Kind::None: return input_dim();
    case ReduceSpec::Kind::Pca: return static_cast<int>(pca_.components.cols());
    default: return static_cast<int>(selected_.size());
  }
}

}  // namespace isense::har
