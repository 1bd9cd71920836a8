#include "isense/pdr/recording_io.hpp"

#include "core/text_fields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "isense/core/atomic_file.hpp"
#include "isense/core/csv.hpp"
#include "isense/core/error.hpp"
#include "isense/pdr/quaternion.hpp"

namespace isense::pdr {

namespace {

using core::InputError;

constexpr double kGravity = 9.80665;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kMaxNormError = 1e-3;
constexpr double kGapFactor = 3.0;
// MT Manager's wrapping counters (as in imu/xsens_columns.hpp).
constexpr std::uint64_t kPacketModulus = 65536;
constexpr std::uint64_t kTickModulus = 4294967296;
constexpr double kTickHz = 10000.0;
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

enum Field { kTime, kAx, kAy, kAz, kGx, kGy, kGz, kMx, kMy, kMz, kQw, kQx, kQy, kQz, kRoll, kPitch, kYaw, kFields };

struct FieldSpec {
  std::string_view key;
  std::string ColumnMap::*member;
  std::array<std::string_view, 4> aliases;  ///< matched while the field keeps its default
};

constexpr std::array<FieldSpec, kFields> kSpecs = {{
    {"time", &ColumnMap::time, {"time", "t", "time_s", "timestamp"}},
    {"ax", &ColumnMap::ax, {"ax", "acc_x"}},
    {"ay", &ColumnMap::ay, {"ay", "acc_y"}},
    {"az", &ColumnMap::az, {"az", "acc_z"}},
    {"gx", &ColumnMap::gx, {"gx", "gyr_x"}},
    {"gy", &ColumnMap::gy, {"gy", "gyr_y"}},
    {"gz", &ColumnMap::gz, {"gz", "gyr_z"}},
    {"mx", &ColumnMap::mx, {"mx", "mag_x"}},
    {"my", &ColumnMap::my, {"my", "mag_y"}},
    {"mz", &ColumnMap::mz, {"mz", "mag_z"}},
    {"qw", &ColumnMap::qw, {"qw", "quat_q0"}},
    {"qx", &ColumnMap::qx, {"qx", "quat_q1"}},
    {"qy", &ColumnMap::qy, {"qy", "quat_q2"}},
    {"qz", &ColumnMap::qz, {"qz", "quat_q3"}},
    {"roll", &ColumnMap::roll, {"roll", "euler_x"}},
    {"pitch", &ColumnMap::pitch, {"pitch", "euler_y"}},
    {"yaw", &ColumnMap::yaw, {"yaw", "euler_z"}},
}};


using core::text::equal_nocase;
using core::text::is_number;
using core::text::trim;

/// A field as written, blanks and one pair of quotes removed.
std::string_view unquote(std::string_view s) { return trim(core::text::unquote(trim(s))); }


bool contains_nocase(std::string_view text, std::string_view word) {
  for (std::size_t i = 0; i + word.size() <= text.size(); ++i)
    if (equal_nocase(text.substr(i, word.size()), word)) return true;
  return false;
}

char detect_delimiter(std::string_view line) { return core::text::detect_delimiter(line, ','); }
void split(std::string_view line, char delim, std::vector<std::string_view>& fields) {
  core::text::split(line, delim, fields, unquote);
}


std::uint64_t parse_counter(std::string_view text, std::uint64_t modulus, const std::string& file, std::size_t line,
                            const std::string& field) {
  text = trim(text);
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || v >= modulus)
    throw InputError(file, line, field,
                     fmt::format("expected an integer counter in 0..{}, got '{}'", modulus - 1, text));
  return v;
}

/// "key: value" of a "//" comment, key matched case-insensitively.
std::optional<std::string_view> comment_value(std::string_view comment, std::string_view key) {
  const std::size_t colon = comment.find(':');
  if (colon == std::string_view::npos || !equal_nocase(trim(comment.substr(0, colon)), key)) return std::nullopt;
  return trim(comment.substr(colon + 1));
}

/// What the "//" lines before the header say (MT Manager writes them).
struct Preamble {
  bool mentions_xsens = false;
  std::optional<double> rate_hz;
  std::optional<Frame> frame;
  std::string frame_name;
};

void read_preamble_line(std::string_view c, const std::string& file, std::size_t line, Preamble& p) {
  p.mentions_xsens = p.mentions_xsens || contains_nocase(c, "MT Manager") || contains_nocase(c, "Xsens");
  for (std::string_view key : {"Update Rate", "Sample rate"}) {
    auto v = comment_value(c, key);
    if (!v) continue;
    if (v->size() >= 2 && equal_nocase(v->substr(v->size() - 2), "Hz")) v = trim(v->substr(0, v->size() - 2));
    const double rate = core::parse_double(*v, file, line, std::string(key));
    if (!(rate > 0)) throw InputError(file, line, std::string(key), "the sample rate must be positive");
    p.rate_hz = rate;
  }
  if (const auto v = comment_value(c, "Coordinate system")) {
    p.frame_name = std::string(*v);
    if (equal_nocase(*v, "NED")) p.frame = Frame::kNedZDown;
    if (equal_nocase(*v, "ENU") || equal_nocase(*v, "NWU")) p.frame = Frame::kEnuZUp;
  }
}

std::string join_header(const std::vector<std::string>& header) {
  std::string s;
  for (const std::string& h : header) s += (s.empty() ? "" : ", ") + h;
  return s;
}

/// Column index per field (-1: not read), checked against the header.
std::array<int, kFields> resolve_columns(const ColumnMap& map, const std::vector<std::string>& header,
                                         const std::string& file, std::size_t line) {
  static const ColumnMap kDefaults;
  std::array<int, kFields> col;
  col.fill(-1);
  for (int f = 0; f < kFields; ++f) {
    const FieldSpec& spec = kSpecs[static_cast<std::size_t>(f)];
    const std::string& name = map.*spec.member;
    if (name.empty()) continue;
    const bool by_default = equal_nocase(name, kDefaults.*spec.member);
    for (std::size_t c = 0; c < header.size(); ++c) {
      bool match = equal_nocase(header[c], name);
      if (by_default)
        for (std::string_view alias : spec.aliases) match = match || (!alias.empty() && equal_nocase(header[c], alias));
      if (!match) continue;
      if (col[static_cast<std::size_t>(f)] >= 0)
        throw InputError(file, line, header[c],
                         fmt::format("ambiguous {} column: both '{}' and '{}' match (choose one with --columns {}=...)",
                                     spec.key, header[static_cast<std::size_t>(col[static_cast<std::size_t>(f)])],
                                     header[c], spec.key));
      col[static_cast<std::size_t>(f)] = static_cast<int>(c);
    }
    if (col[static_cast<std::size_t>(f)] < 0 && !by_default)
      throw InputError(file, line, name,
                       fmt::format("column mapped to {} is not in the header (columns: {})", spec.key, join_header(header)));
  }
  for (int f = 0; f < kFields; ++f)
    for (int g = 0; g < f; ++g)
      if (col[static_cast<std::size_t>(f)] >= 0 && col[static_cast<std::size_t>(f)] == col[static_cast<std::size_t>(g)])
        throw InputError(file, line, header[static_cast<std::size_t>(col[static_cast<std::size_t>(f)])],
                         fmt::format("one column mapped to both {} and {}", kSpecs[static_cast<std::size_t>(g)].key,
                                     kSpecs[static_cast<std::size_t>(f)].key));
  for (int f = kAx; f <= kGz; ++f)
    if (col[static_cast<std::size_t>(f)] < 0) {
      const FieldSpec& spec = kSpecs[static_cast<std::size_t>(f)];
      const std::string& name = map.*spec.member;
      if (name.empty()) throw InputError(file, line, std::string(spec.key), "a required column cannot be disabled");
      throw InputError(file, line, name,
                       fmt::format("missing required column '{}' (map one with --columns {}=<header name>; columns: {})",
                                   name, spec.key, join_header(header)));
    }
  // Optional groups come whole or not at all.
  const auto group = [&](int first, int count, const char* what) {
    int found = 0;
    for (int f = first; f < first + count; ++f) found += col[static_cast<std::size_t>(f)] >= 0;
    if (found == 0 || found == count) return;
    for (int f = first; f < first + count; ++f)
      if (col[static_cast<std::size_t>(f)] < 0) {
        const FieldSpec& spec = kSpecs[static_cast<std::size_t>(f)];
        throw InputError(file, line, (map.*spec.member).empty() ? std::string(spec.key) : map.*spec.member,
                         fmt::format("incomplete {}: column '{}' is missing", what, spec.key));
      }
  };
  group(kMx, 3, "magnetic field (needs mx, my, mz)");
  group(kQw, 4, "quaternion (needs qw, qx, qy, qz)");
  group(kRoll, 3, "Euler angles (need roll, pitch, yaw)");
  return col;
}

/// Reads the file line by line into per-field columns; every per-line check is here.
class UnitParser {
 public:
  UnitParser(const std::filesystem::path& path, const UnitReadOptions& o) : file_(path.string()), o_(o) {}
  UnitRecording parse(BodyUnit unit);

 private:
  bool next_content_line();
  void plan(std::size_t header_line);
  void add_row();
  void add_time(double t, std::size_t c);
  std::string label(int f) const { return header_[static_cast<std::size_t>(col_[static_cast<std::size_t>(f)])]; }
  bool has(int f) const { return col_[static_cast<std::size_t>(f)] >= 0; }
  void warn(const std::string& message) const {
    if (o_.warning) o_.warning(message);
  }

  std::string file_;
  const UnitReadOptions& o_;
  std::ifstream in_;
  std::string line_;
  std::string_view content_;
  std::size_t line_no_ = 0;
  bool in_preamble_ = true;
  Preamble preamble_;
  char delim_ = ',';
  std::vector<std::string> header_;
  std::vector<std::string_view> fields_;
  std::array<int, kFields> col_{};
  bool xsens_ = false;
  int fine_col_ = -1, packet_col_ = -1;
  std::array<std::vector<double>, kFields> values_;
  std::vector<std::size_t> lines_;
  std::uint64_t prev_counter_ = 0, counter_total_ = 0;
  double prev_time_ = 0;
};

bool UnitParser::next_content_line() {
  while (std::getline(in_, line_)) {
    ++line_no_;
    std::string_view v = line_;
    if (line_no_ == 1 && v.starts_with(kUtf8Bom)) v.remove_prefix(kUtf8Bom.size());
    const std::string_view t = trim(v);
    if (t.empty()) continue;
    if (t.starts_with('#') || t.starts_with("//")) {
      if (in_preamble_ && t.starts_with("//")) read_preamble_line(trim(t.substr(2)), file_, line_no_, preamble_);
      continue;
    }
    content_ = v;
    return true;
  }
  if (in_.bad()) throw InputError(file_, line_no_ + 1, "", "read error");
  return false;
}

void UnitParser::plan(std::size_t header_line) {
  delim_ = detect_delimiter(content_);
  split(content_, delim_, fields_);
  if (fields_.size() > 1 && fields_.back().empty()) fields_.pop_back();  // trailing delimiter
  if (std::all_of(fields_.begin(), fields_.end(), is_number))
    throw InputError(file_, header_line, "header", "no header line: the first line must name the columns");
  for (std::size_t c = 0; c < fields_.size(); ++c) {
    if (fields_[c].empty()) throw InputError(file_, header_line, fmt::format("column {}", c + 1), "empty column name");
    header_.emplace_back(fields_[c]);
    if (equal_nocase(fields_[c], "SampleTimeFine")) fine_col_ = static_cast<int>(c);
    if (equal_nocase(fields_[c], "PacketCounter")) packet_col_ = static_cast<int>(c);
  }
  xsens_ = fine_col_ >= 0 || packet_col_ >= 0 || preamble_.mentions_xsens;
  col_ = resolve_columns(o_.columns, header_, file_, header_line);
  if (!has(kTime)) {
    if (!xsens_)
      throw InputError(file_, header_line, o_.columns.time.empty() ? "time" : o_.columns.time,
                       fmt::format("missing time column '{}' (map one with --columns time=<header name>; columns: {})",
                                   o_.columns.time, join_header(header_)));
    if (fine_col_ < 0 && !preamble_.rate_hz)
      throw InputError(file_, header_line, "time",
                       "Xsens export without a time base: needs a time column, SampleTimeFine, or an "
                       "'Update Rate'/'Sample rate' header line");
  }
}

void UnitParser::add_time(double t, std::size_t c) {
  if (!lines_.empty() && !(t > prev_time_)) {
    const std::string field = header_[c];
    if (t == prev_time_)
      throw InputError(file_, line_no_, field,
                       fmt::format("duplicate timestamp {} (also on line {})", t, lines_.back()));
    throw InputError(file_, line_no_, field,
                     fmt::format("timestamp {} is before the previous one, {} (line {}); rows must be in time order",
                                 t, prev_time_, lines_.back()));
  }
  prev_time_ = t;
  values_[kTime].push_back(t);
}

void UnitParser::add_row() {
  split(content_, delim_, fields_);
  if (fields_.size() == header_.size() + 1 && fields_.back().empty()) fields_.pop_back();  // MT Manager's trailing tab
  if (fields_.size() != header_.size()) {
    const std::string field =
        fields_.size() < header_.size() ? header_[fields_.size()] : fmt::format("column {}", header_.size() + 1);
    throw InputError(file_, line_no_, field, fmt::format("expected {} columns, got {}", header_.size(), fields_.size()));
  }
  for (int f = kAx; f < kFields; ++f)
    if (has(f))
      values_[static_cast<std::size_t>(f)].push_back(core::parse_double(
          fields_[static_cast<std::size_t>(col_[static_cast<std::size_t>(f)])], file_, line_no_, label(f)));
  if (has(kQw)) {
    const std::size_t i = values_[kQw].size() - 1;
    const double norm = std::sqrt(values_[kQw][i] * values_[kQw][i] + values_[kQx][i] * values_[kQx][i] +
                                  values_[kQy][i] * values_[kQy][i] + values_[kQz][i] * values_[kQz][i]);
    if (!(std::abs(norm - 1) <= kMaxNormError))
      throw InputError(file_, line_no_, label(kQw),
                       fmt::format("quaternion ({}, {}, {}, {}) has norm {:.6g}, not 1 (tolerance {})", values_[kQw][i],
                                   values_[kQx][i], values_[kQy][i], values_[kQz][i], norm, kMaxNormError));
  }
  if (has(kTime)) {
    const auto c = static_cast<std::size_t>(col_[kTime]);
    add_time(core::parse_double(fields_[c], file_, line_no_, header_[c]), c);
  } else if (fine_col_ >= 0 || packet_col_ >= 0) {
    const bool fine = fine_col_ >= 0;
    const auto c = static_cast<std::size_t>(fine ? fine_col_ : packet_col_);
    const std::uint64_t modulus = fine ? kTickModulus : kPacketModulus;
    const std::uint64_t v = parse_counter(fields_[c], modulus, file_, line_no_, header_[c]);
    if (lines_.empty()) {
      counter_total_ = fine ? v : 0;
    } else {
      const std::uint64_t step = (v + modulus - prev_counter_) % modulus;
      if (step == 0)
        throw InputError(file_, line_no_, header_[c], fmt::format("duplicate {} {} (also on line {})", header_[c], v, lines_.back()));
      if (step > modulus / 2)  // a jump back (re-sorted or concatenated files), not a wrap
        throw InputError(file_, line_no_, header_[c],
                         fmt::format("{} went back from {} to {} (line {})", header_[c], prev_counter_, v, lines_.back()));
      counter_total_ += step;
    }
    prev_counter_ = v;
    values_[kTime].push_back(fine ? static_cast<double>(counter_total_) / kTickHz
                                  : static_cast<double>(counter_total_) / *preamble_.rate_hz);
  } else {
    values_[kTime].push_back(static_cast<double>(lines_.size()) / *preamble_.rate_hz);
  }
  lines_.push_back(line_no_);
}

Eigen::MatrixX3d take3(const std::array<std::vector<double>, kFields>& v, int first, double scale, double flip) {
  const auto n = static_cast<Eigen::Index>(v[static_cast<std::size_t>(first)].size());
  Eigen::MatrixX3d m(n, 3);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    m(k, 0) = v[static_cast<std::size_t>(first)][i] * scale;
    m(k, 1) = v[static_cast<std::size_t>(first + 1)][i] * scale * flip;
    m(k, 2) = v[static_cast<std::size_t>(first + 2)][i] * scale * flip;
  }
  return m;
}

UnitRecording UnitParser::parse(BodyUnit unit) {
  in_.open(file_, std::ios::binary);
  if (!in_) throw InputError(file_, 0, "", "cannot open file");
  if (!next_content_line()) throw InputError(file_, 0, "", "empty file: no header and no data");
  in_preamble_ = false;
  const std::size_t header_line = line_no_;
  plan(header_line);
  while (next_content_line()) add_row();
  const std::size_t n = lines_.size();
  if (n < 2)
    throw InputError(file_, n == 0 ? header_line : lines_.back(), "",
                     fmt::format("needs at least 2 data rows, has {}", n));

  const Frame frame = o_.frame.value_or(preamble_.frame.value_or(Frame::kEnuZUp));
  if (o_.frame && preamble_.frame && *o_.frame != *preamble_.frame)
    warn(fmt::format("{}: the file declares coordinate system {}, but {} was given; using the given frame", file_,
                     preamble_.frame_name, *o_.frame == Frame::kNedZDown ? "NED" : "z-up"));
  const double flip = frame == Frame::kNedZDown ? -1.0 : 1.0;
  const double angle_scale = o_.angle.value_or(xsens_ ? AngleUnit::kDeg : AngleUnit::kRad) == AngleUnit::kDeg ? kRadPerDeg : 1.0;

  UnitRecording u;
  u.unit = unit;
  u.time = Eigen::Map<const Eigen::VectorXd>(values_[kTime].data(), static_cast<Eigen::Index>(n));
  if (has(kTime)) {
    u.time *= o_.time_scale;
    for (Eigen::Index k = 1; k < u.time.size(); ++k)
      if (!(u.time[k] > u.time[k - 1]))
        throw InputError(file_, lines_[static_cast<std::size_t>(k)], label(kTime),
                         "timestamps collapse after time_scale; use a larger scale");
  }
  u.accel = take3(values_, kAx, o_.accel == AccelUnit::kG ? kGravity : 1.0, flip);
  u.gyro = take3(values_, kGx, o_.rate == RateUnit::kDegPerS ? kRadPerDeg : 1.0, flip);
  if (has(kMx)) u.mag = take3(values_, kMx, 1.0, flip);
  if (has(kQw) || has(kRoll)) {
    u.orientation.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Quaterniond q =
          has(kQw) ? Eigen::Quaterniond(values_[kQw][i], values_[kQx][i], values_[kQy][i], values_[kQz][i]).normalized()
                   : from_euler_zyx(values_[kRoll][i] * angle_scale, values_[kPitch][i] * angle_scale,
                                    values_[kYaw][i] * angle_scale);
      if (frame == Frame::kNedZDown) q = Eigen::Quaterniond(q.w(), q.x(), -q.y(), -q.z());
      u.orientation[i] = q;
    }
  }

  const std::size_t gaps = count_time_gaps(u.time, kGapFactor);
  if (gaps > 0) {
    Eigen::Index longest = 1;
    for (Eigen::Index k = 1; k < u.time.size(); ++k)
      if (u.time[k] - u.time[k - 1] > u.time[longest] - u.time[longest - 1]) longest = k;
    warn(fmt::format("{}: {} time gap{} longer than {}x the median step (longest {:.6g} s, ending on line {}); "
                     "time is used as given",
                     file_, gaps, gaps == 1 ? "" : "s", kGapFactor, u.time[longest] - u.time[longest - 1],
                     lines_[static_cast<std::size_t>(longest)]));
  }
  u.Validate(file_);
  return u;
}

}  // namespace

namespace {
double as_written(const std::string& text) {
  double v = 0;
  std::from_chars(text.data(), text.data() + text.size(), v);
  return v;
}
}  // namespace

void UnitReadOptions::Validate() const {
  if (!(std::isfinite(time_scale) && time_scale > 0)) throw core::OptionError("time_scale", "must be finite and > 0");
}

ColumnMap parse_column_map(std::string_view spec) {
  ColumnMap map;
  std::array<bool, kFields> seen{};
  std::string_view rest = spec;
  while (!trim(rest).empty()) {
    const std::size_t comma = rest.find(',');
    const std::string_view pair = trim(rest.substr(0, comma));
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    if (pair.empty()) continue;
    const std::size_t eq = pair.find('=');
    if (eq == std::string_view::npos)
      throw core::OptionError("columns", fmt::format("'{}' is not key=header_name", pair));
    const std::string_view key = trim(pair.substr(0, eq));
    const auto it = std::find_if(kSpecs.begin(), kSpecs.end(), [&](const FieldSpec& s) { return equal_nocase(s.key, key); });
    if (it == kSpecs.end())
      throw core::OptionError("columns", fmt::format("unknown key '{}' in '{}' (keys: time, ax, ay, az, gx, gy, gz, "
                                                     "mx, my, mz, qw, qx, qy, qz, roll, pitch, yaw)",
                                                     key, pair));
    const auto f = static_cast<std::size_t>(it - kSpecs.begin());
    if (seen[f]) throw core::OptionError("columns", fmt::format("key '{}' given twice", it->key));
    seen[f] = true;
    map.*(it->member) = std::string(unquote(pair.substr(eq + 1)));
  }
  return map;
}

std::size_t count_time_gaps(const Eigen::VectorXd& time, double factor) {
  if (time.size() < 3) return 0;
  std::vector<double> dt(static_cast<std::size_t>(time.size() - 1));
  for (std::size_t i = 0; i < dt.size(); ++i) dt[i] = time[static_cast<Eigen::Index>(i + 1)] - time[static_cast<Eigen::Index>(i)];
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  return static_cast<std::size_t>(std::count_if(dt.begin(), dt.end(), [&](double d) { return d > factor * median; }));
}

UnitRecording read_unit_csv(const std::filesystem::path& path, BodyUnit unit, const UnitReadOptions& options) {
  options.Validate();
  return UnitParser(path, options).parse(unit);
}

Recording read_recording_dir(const std::filesystem::path& dir, const UnitReadOptions& options) {
  options.Validate();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw InputError(dir.string(), 0, "", "not a directory");
  Recording rec;
  for (const BodyUnit unit : kBodyUnits) {
    const std::filesystem::path csv = dir / (std::string(to_string(unit)) + ".csv");
    const std::filesystem::path txt = dir / (std::string(to_string(unit)) + ".txt");
    const bool has_csv = std::filesystem::is_regular_file(csv, ec), has_txt = std::filesystem::is_regular_file(txt, ec);
    if (has_csv && has_txt)
      throw InputError(dir.string(), 0, "",
                       fmt::format("both {0}.csv and {0}.txt exist; keep one", to_string(unit)));
    if (has_csv || has_txt) rec.units.push_back(read_unit_csv(has_csv ? csv : txt, unit, options));
  }
  if (rec.units.empty())
    throw InputError(dir.string(), 0, "",
                     "no unit files: expected one or more of left_foot, right_foot, left_knee, right_knee, chest "
                     "(.csv or .txt)");
  return rec;
}

void write_unit_csv(const std::filesystem::path& path, const UnitRecording& u) {
  u.Validate(path.string());
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "time,ax,ay,az,gx,gy,gz{}{}\n", u.has_mag() ? ",mx,my,mz" : "",
                 u.has_orientation() ? ",qw,qx,qy,qz" : "");
  std::string prev_time;
  for (Eigen::Index k = 0; k < u.time.size(); ++k) {
    const std::string t = fmt::format("{:.9g}", u.time[k]);
    if (k > 0 && !(as_written(t) > as_written(prev_time)))
      throw std::invalid_argument(fmt::format("{}: samples {} and {} (t = {}) are closer than 9 significant digits",
                                              path.string(), k - 1, k, t));
    out.append(t);
    for (int c = 0; c < 3; ++c) fmt::format_to(std::back_inserter(out), ",{:.9g}", u.accel(k, c));
    for (int c = 0; c < 3; ++c) fmt::format_to(std::back_inserter(out), ",{:.9g}", u.gyro(k, c));
    if (u.has_mag())
      for (int c = 0; c < 3; ++c) fmt::format_to(std::back_inserter(out), ",{:.9g}", u.mag(k, c));
    if (u.has_orientation()) {
      const Eigen::Quaterniond& q = u.orientation[static_cast<std::size_t>(k)];
      fmt::format_to(std::back_inserter(out), ",{:.9g},{:.9g},{:.9g},{:.9g}", q.w(), q.x(), q.y(), q.z());
    }
    out.push_back('\n');
    prev_time = t;
  }
  core::write_file_atomic(path, std::string_view(out.data(), out.size()));
}

}  // namespace isense::pdr
