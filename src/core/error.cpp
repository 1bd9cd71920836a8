#include "isense/core/error.hpp"

namespace isense::core {
namespace {
std::string compose(const std::string& file, std::size_t line, const std::string& field,
                    const std::string& reason) {
  std::string s;
  if (!file.empty()) s += file;
  if (line > 0) s += (s.empty() ? "line " : ":") + std::to_string(line);
  if (!s.empty()) s += ": ";
  if (!field.empty()) s += field + ": ";
  return s + reason;
}
}  // namespace

InputError::InputError(std::string file, std::size_t line, std::string field,
                       const std::string& reason)
    : std::runtime_error(compose(file, line, field, reason)),
      file_(std::move(file)), line_(line), field_(std::move(field)), reason_(reason) {}

}  // namespace isense::core
