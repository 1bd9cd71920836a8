#pragma once
/// Named, versioned feature sets: the thesis's 1,170 features (Sec. 4.3) and the
/// person- and mounting-robust set of docs/har-beyond.md. A model file records the name,
/// so a model is only ever fed the features it was trained on.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "isense/har/dataset.hpp"

namespace isense::har {

/// "altun2011-1170" (kFeatureSet) and "isense-invariant-v1" (kInvariantFeatureSet).
std::vector<std::string> feature_set_names();
/// Throws std::invalid_argument naming the known sets for an unknown name.
void check_feature_set(const std::string& set);
int feature_set_size(const std::string& set);
std::vector<std::string> feature_set_feature_names(const std::string& set);
Eigen::VectorXd extract_feature_set(const std::string& set, const Segment& segment);
Eigen::MatrixXd extract_feature_set(const std::string& set, const Dataset& data, unsigned threads = 0);

}  // namespace isense::har
