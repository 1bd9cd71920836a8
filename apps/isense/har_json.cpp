#include "har_json.hpp"

#include <algorithm>

namespace isense::cli {

namespace {

nlohmann::json matrix_json(const Eigen::MatrixXi& m) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    out.push_back(row);
  }
  return out;
}

}  // namespace

nlohmann::json to_json(const har::TrackResult& r) {
  nlohmann::json per = nlohmann::json::object();
  for (std::size_t f = 0; f < r.subjects.size(); ++f) per["p" + std::to_string(r.subjects[f] + 1)] = r.per_subject[f];
  nlohmann::json j{{"recipe", r.recipe},
                   {"track", r.track},
                   {"cv", "l1o"},
                   {"feature_set", r.feature_set},
                   {"accuracy", r.accuracy},
                   {"std", r.std},
                   {"min_subject", r.per_subject.empty() ? 0.0 : *std::min_element(r.per_subject.begin(), r.per_subject.end())},
                   {"per_subject", per},
                   {"confusion", matrix_json(r.confusion)},
                   {"cost",
                    {{"train_seconds", r.train_seconds},
                     {"selection_seconds_per_fold", r.selection_seconds},
                     {"predict_ms_per_segment", r.predict_ms},
                     {"model_bytes", r.model_bytes}}}};
  if (!r.chosen.empty()) j["chosen_shrinkage"] = r.chosen;
  return j;
}

nlohmann::json to_json(const har::EvaluationResult& r) {
  const nlohmann::json confusion = matrix_json(r.confusion);
  nlohmann::json j{{"classifier", r.classifier},
                   {"cv", r.cv},
                   {"mode", r.mode},
                   {"reduce", r.reduce},
                   {"accuracy", r.accuracy},
                   {"std", r.std},
                   {"accuracy_per_repetition", r.accuracy_per_repetition},
                   {"accuracy_per_fold", r.accuracy_per_fold},
                   {"confusion", confusion},
                   {"unclassified", std::vector<int>(r.unclassified.data(), r.unclassified.data() + r.unclassified.size())},
                   {"timings",
                    {{"train_seconds_per_fold", r.train_seconds_per_fold},
                     {"pipeline_seconds_per_fold", r.pipeline_seconds_per_fold},
                     {"predict_ms_per_vector", r.predict_ms_per_vector}}},
                   {"model_bytes", r.model_bytes}};
  if (!r.fold_subject.empty()) {
    nlohmann::json per = nlohmann::json::object();
    for (std::size_t f = 0; f < r.fold_subject.size(); ++f)
      per["p" + std::to_string(r.fold_subject[f] + 1)] = r.accuracy_per_fold[f];
    j["per_subject"] = per;
  }
  return j;
}

}  // namespace isense::cli
