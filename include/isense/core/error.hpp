#pragma once
/// Errors raised at isense's public boundaries (files, CLI, API).
#include <cstddef>
#include <stdexcept>
#include <string>

namespace isense::core {

/// Bad input: names the file, line (1-based, 0 = not line-specific) and field at fault.
/// what() reads "<file>:<line>: <field>: <reason>", omitting empty parts.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::size_t line, std::string field, const std::string& reason);
  const std::string& file() const noexcept { return file_; }
  std::size_t line() const noexcept { return line_; }
  const std::string& field() const noexcept { return field_; }
  const std::string& reason() const noexcept { return reason_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string field_;
  std::string reason_;
};

/// An options struct violates a constraint; names the field.
class OptionError : public std::invalid_argument {
 public:
  OptionError(const std::string& field, const std::string& constraint)
      : std::invalid_argument(field + ": " + constraint) {}
};

}  // namespace isense::core
