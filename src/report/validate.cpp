#include "report/validate.hpp"

#include <cmath>
#include <sstream>

#include "isense/core/error.hpp"

namespace isense::report::detail {
namespace {

constexpr int kMinSide = 100;
constexpr int kMaxSide = 10000;

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// Length of the UTF-8 sequence starting at lead byte c, 0 if c cannot start one.
std::size_t sequence_length(unsigned char c) {
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) return 2;
  if (c >= 0xE0 && c <= 0xEF) return 3;
  if (c >= 0xF0 && c <= 0xF4) return 4;
  return 0;
}

void check_point_set(const core::PointSet& points, std::size_t min_rows, const std::string& field) {
  require(points.cols() == 2 || points.cols() == 3, field,
          "must have 2 or 3 columns (has " + std::to_string(points.cols()) + ")");
  require(static_cast<std::size_t>(points.rows()) >= min_rows, field,
          "must have at least " + std::to_string(min_rows) + " point(s)");
  for (Eigen::Index r = 0; r < points.rows(); ++r) {
    for (Eigen::Index c = 0; c < points.cols(); ++c) {
      require(std::isfinite(points(r, c)), field + "(" + std::to_string(r) + ", " +
                  std::to_string(c) + ")", "must be finite (is " + number(points(r, c)) + ")");
    }
  }
}

}  // namespace

void fail(const std::string& field, const std::string& constraint) {
  throw core::OptionError(field, constraint);
}

std::string indexed(const std::string& name, std::size_t i) {
  return name + "[" + std::to_string(i) + "]";
}

void check_text(const std::string& text, const std::string& field) {
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t n = sequence_length(c);
    require(n != 0 && i + n <= text.size(), field, "must be valid UTF-8");
    for (std::size_t k = 1; k < n; ++k) {
      require((static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80, field,
              "must be valid UTF-8");
    }
    require(c >= 0x20 && c != 0x7F, field, "must not contain control characters");
    i += n;
  }
}

void check_figure(const Figure& figure, const std::string& prefix) {
  const std::string limits = "must be in [" + std::to_string(kMinSide) + ", " +
                             std::to_string(kMaxSide) + "]";
  require(figure.width_px >= kMinSide && figure.width_px <= kMaxSide, prefix + ".width_px", limits);
  require(figure.height_px >= kMinSide && figure.height_px <= kMaxSide, prefix + ".height_px",
          limits);
  check_text(figure.title, prefix + ".title");
  check_text(figure.x_label, prefix + ".x_label");
  check_text(figure.y_label, prefix + ".y_label");
}

void check_values(const std::vector<double>& values, const std::string& field, bool positive) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    require(std::isfinite(values[i]), indexed(field, i),
            "must be finite (is " + number(values[i]) + ")");
    if (positive) {
      require(values[i] > 0.0, indexed(field, i),
              "must be > 0 on a log axis (is " + number(values[i]) + ")");
    }
  }
}

void check_size(std::size_t size, std::size_t expected, const std::string& field,
                const std::string& expected_what) {
  require(size == expected, field,
          "has " + std::to_string(size) + " values, " + expected_what + " has " +
              std::to_string(expected));
}

void check_range(const std::optional<AxisRange>& range, const std::string& field, bool positive) {
  if (!range) return;
  require(std::isfinite(range->min) && std::isfinite(range->max), field,
          "min and max must be finite");
  require(range->min < range->max, field, "min must be < max");
  if (positive) require(range->min > 0.0, field, "min must be > 0 on a log axis");
}

void check_relative(double value, const std::string& field) {
  require(std::isfinite(value) && value > 0.0, field, "must be finite and > 0");
}

void check_point_layer(const PointLayer& layer, const std::string& field) {
  check_text(layer.name, field + ".name");
  check_point_set(layer.points, 1, field + ".points");
  require(layer.marker != Marker::kNone, field + ".marker", "must not be kNone");
  check_relative(layer.marker_scale, field + ".marker_scale");
}

void check_polyline_layer(const PolylineLayer& layer, const std::string& field) {
  check_text(layer.name, field + ".name");
  check_point_set(layer.vertices, 2, field + ".vertices");
  require(layer.style != LineStyle::kNone, field + ".style", "must not be kNone");
  check_relative(layer.line_width, field + ".line_width");
}

}  // namespace isense::report::detail
