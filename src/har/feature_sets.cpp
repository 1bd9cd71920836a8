#include "isense/har/feature_sets.hpp"

#include <stdexcept>

#include "isense/har/features.hpp"
#include "isense/har/invariant_features.hpp"
#include "isense/har/model_file.hpp"

namespace isense::har {

std::vector<std::string> feature_set_names() { return {kFeatureSet, kInvariantFeatureSet}; }

void check_feature_set(const std::string& set) {
  if (set == kFeatureSet || set == kInvariantFeatureSet) return;
  throw std::invalid_argument("unknown feature set '" + set + "' (known: " + std::string(kFeatureSet) + ", " +
                              kInvariantFeatureSet + ")");
}

int feature_set_size(const std::string& set) {
  check_feature_set(set);
  return set == kFeatureSet ? kNumFeatures : kNumInvariantFeatures;
}

std::vector<std::string> feature_set_feature_names(const std::string& set) {
  check_feature_set(set);
  return set == kFeatureSet ? feature_names() : invariant_feature_names();
}

Eigen::VectorXd extract_feature_set(const std::string& set, const Segment& segment) {
  check_feature_set(set);
  return set == kFeatureSet ? extract_features(segment) : extract_invariant_features(segment);
}

Eigen::MatrixXd extract_feature_set(const std::string& set, const Dataset& data, unsigned threads) {
  check_feature_set(set);
  return set == kFeatureSet ? extract_features(data, threads) : extract_invariant_features(data, threads);
}

}  // namespace isense::har
