#pragma once
/// Numeric CSV: comma-separated, optional header line, '#' comment lines, blank lines
/// ignored. Every malformed input throws InputError naming file, line and field.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "isense/core/point_set.hpp"

namespace isense::core {

/// Parses one numeric field. Rejects empty, non-numeric, trailing garbage, NaN and ±inf.
double parse_double(std::string_view text, const std::string& file, std::size_t line,
                    const std::string& field);

struct CsvTable {
  std::vector<std::string> header;   ///< column names; empty when the file has no header
  Eigen::MatrixXd values;            ///< rows × columns
  std::vector<std::size_t> line_of;  ///< 1-based source line of each row
};

/// Reads a numeric table. A first non-comment line with any non-numeric field is the
/// header. expected_columns = 0 accepts any width, but all rows must agree.
/// Empty files (no data rows) are an error.
CsvTable read_csv(const std::filesystem::path& path, std::size_t expected_columns = 0);

/// Same, from text already in memory; `name` is used in error messages.
CsvTable parse_csv(std::string_view text, const std::string& name,
                   std::size_t expected_columns = 0);

/// Point set with 2 (x,y) or 3 (x,y,z) columns.
PointSet read_points_csv(const std::filesystem::path& path);

/// Writes "x,y" or "x,y,z" header and rows with full precision, atomically.
void write_points_csv(const std::filesystem::path& path, const PointSet& points);

}  // namespace isense::core
