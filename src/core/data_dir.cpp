#include "isense/core/data_dir.hpp"

#include <cstdlib>

namespace isense::core {

std::filesystem::path embedded_data_dir() {
  if (const char* env = std::getenv("ISENSE_DATA_DIR"); env && *env) return env;
  return ISENSE_DATA_DIR;
}

}  // namespace isense::core
