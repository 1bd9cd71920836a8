#pragma once
/// Parses the text of one segment file (rows of 45 comma-separated numbers). Private.
#include <string>
#include <string_view>

#include "isense/har/dataset.hpp"

namespace isense::har::detail {

/// Parses `text`; `name` is the file (or "archive!member") used in errors. With
/// `require_125_rows` the file must hold exactly kSamplesPerSegment rows, otherwise at
/// least one. Every row must hold kNumChannels finite numbers. Blank lines are allowed
/// only at the end; CRLF line ends are accepted. Throws core::InputError(name, line,
/// "column C", reason) on the first defect.
Segment parse_segment(std::string_view text, const std::string& name, bool require_125_rows);

}  // namespace isense::har::detail
