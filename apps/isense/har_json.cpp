#include "har_json.hpp"

namespace isense::cli {

nlohmann::json to_json(const har::EvaluationResult& r) {
  nlohmann::json confusion = nlohmann::json::array();
  for (Eigen::Index i = 0; i < r.confusion.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < r.confusion.cols(); ++j) row.push_back(r.confusion(i, j));
    confusion.push_back(row);
  }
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
