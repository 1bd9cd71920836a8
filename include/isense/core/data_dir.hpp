#pragma once
/// Where the small embedded data sets live (the repository's data/ folder).
#include <filesystem>

namespace isense::core {

/// $ISENSE_DATA_DIR if set, else the source tree's data/ folder fixed at build time.
std::filesystem::path embedded_data_dir();

}  // namespace isense::core
