#pragma once
/// Boundary checks for the figure structs. Each throws core::OptionError (a
/// std::invalid_argument) whose message starts with the full field name, e.g.
/// "LinePlot.series[1].y[3]: must be finite".
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "isense/report/figure.hpp"
#include "isense/report/overlay.hpp"

namespace isense::report::detail {

[[noreturn]] void fail(const std::string& field, const std::string& constraint);
inline void require(bool ok, const std::string& field, const std::string& constraint) {
  if (!ok) fail(field, constraint);
}

/// "name[i]"
std::string indexed(const std::string& name, std::size_t i);

/// Text is valid UTF-8 without control characters.
void check_text(const std::string& text, const std::string& field);
/// Size limits and the three texts of the frame.
void check_figure(const Figure& figure, const std::string& prefix);
/// Every value finite (and > 0 when positive is set).
void check_values(const std::vector<double>& values, const std::string& field,
                  bool positive = false);
void check_size(std::size_t size, std::size_t expected, const std::string& field,
                const std::string& expected_what);
/// min < max, both finite (and > 0 when positive is set).
void check_range(const std::optional<AxisRange>& range, const std::string& field,
                 bool positive = false);
void check_relative(double value, const std::string& field);  ///< finite and > 0
void check_point_layer(const PointLayer& layer, const std::string& field);
void check_polyline_layer(const PolylineLayer& layer, const std::string& field);

}  // namespace isense::report::detail
