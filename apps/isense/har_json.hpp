#pragma once
// JSON views of activity-recognition results, shared by the har commands and the demo.
#include <nlohmann/json.hpp>

#include "isense/har/beyond.hpp"
#include "isense/har/evaluation.hpp"

namespace isense::cli {

nlohmann::json to_json(const har::EvaluationResult& r);
nlohmann::json to_json(const har::TrackResult& r);

}  // namespace isense::cli
