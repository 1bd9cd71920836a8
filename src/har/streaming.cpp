// Streaming activity recognition: the sliding-window classifier and the stream line parser.
#include "isense/har/streaming.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "core/text_fields.hpp"
#include "isense/core/error.hpp"

namespace isense::har {
namespace {

constexpr Eigen::Index kWindow = kSamplesPerSegment;

std::string column_field(std::size_t col) { return "column " + std::to_string(col + 1); }

/// Splits at runs of blanks (whitespace-delimited streams); `line` is already trimmed.
void split_blanks(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && core::text::is_blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !core::text::is_blank(line[i])) ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
}

void split_fields(std::string_view line, char delim, std::vector<std::string_view>& fields) {
  if (delim == ' ') split_blanks(line, fields);
  else core::text::split(line, delim, fields, core::text::trim);
}

bool all_numbers(const std::vector<std::string_view>& fields) {
  for (const auto f : fields)
    if (!core::text::is_number(f)) return false;
  return true;
}

}  // namespace

StreamClassifier::StreamClassifier(const TrainedModel& model, int hop)
    : model_(model), hop_(hop), ring_(kWindow, kNumChannels), window_(1), source_(1, "stream") {
  if (hop < 1) throw std::invalid_argument("StreamClassifier: hop must be >= 1, got " + std::to_string(hop));
  if (!model.classifier) throw std::invalid_argument("StreamClassifier: the model has no classifier");
  window_[0].resize(kWindow, kNumChannels);
}

std::optional<StreamLabel> StreamClassifier::push(const Eigen::Ref<const Eigen::RowVectorXd>& sample) {
  if (sample.size() != kNumChannels)
    throw std::invalid_argument("StreamClassifier::push: expected " + std::to_string(kNumChannels) +
                                " values, got " + std::to_string(sample.size()));
  if (!sample.allFinite()) throw std::invalid_argument("StreamClassifier::push: non-finite value");
  ring_.row(static_cast<Eigen::Index>(count_ % kWindow)) = sample;
  ++count_;
  if (count_ < kWindow || (count_ - kWindow) % hop_ != 0) return std::nullopt;

  // The oldest sample sits at the next write position; unroll the ring in time order.
  const auto start = static_cast<Eigen::Index>(count_ % kWindow);
  Segment& w = window_[0];
  w.topRows(kWindow - start) = ring_.bottomRows(kWindow - start);
  w.bottomRows(start) = ring_.topRows(start);
  const Prediction p = predict_segments(model_, window_, source_).front();

  StreamLabel out;
  out.sample_index = count_ - 1;
  out.time_s = static_cast<double>(count_) / kSampleRateHz;
  out.label = p.label;
  out.score = p.score;
  const auto idx = static_cast<std::size_t>(p.label);
  out.name = p.label < 0 ? "unclassified"
             : idx < model_.class_names.size() ? model_.class_names[idx]
                                               : "A" + std::to_string(p.label + 1);
  return out;
}

StreamLineParser::StreamLineParser(std::string source_name) : source_(std::move(source_name)) {
  fields_.reserve(kNumChannels + 1);
}

bool StreamLineParser::parse(const std::string& line, Eigen::RowVectorXd& sample) {
  ++line_;
  const std::string_view text = core::text::trim(line);  // also drops a CRLF's '\r'
  if (text.empty()) return false;

  char delim = delim_;
  if (delim == 0) delim = core::text::detect_delimiter(text, ' ');
  split_fields(text, delim, fields_);
  if (!seen_first_) {
    seen_first_ = true;
    if (!all_numbers(fields_)) return false;  // a header: column names
  }
  delim_ = delim;  // fixed by the first data line

  if (fields_.size() != static_cast<std::size_t>(kNumChannels))
    throw core::InputError(source_, line_, column_field(std::min(fields_.size(), std::size_t{kNumChannels})),
                           "expected " + std::to_string(kNumChannels) + " fields, found " +
                               std::to_string(fields_.size()));
  if (sample.size() != kNumChannels) sample.resize(kNumChannels);
  for (std::size_t c = 0; c < fields_.size(); ++c) {
    std::string_view f = fields_[c];
    if (f.empty()) throw core::InputError(source_, line_, column_field(c), "empty field");
    const std::string_view shown = f;
    if (f.size() > 1 && f[0] == '+' && f[1] != '-') f.remove_prefix(1);  // from_chars rejects '+'
    double v = 0;
    const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (ec == std::errc::result_out_of_range)
      throw core::InputError(source_, line_, column_field(c), "number out of range: '" + std::string(shown) + "'");
    if (ec != std::errc() || ptr != f.data() + f.size())
      throw core::InputError(source_, line_, column_field(c), "not a number: '" + std::string(shown) + "'");
    if (!std::isfinite(v))
      throw core::InputError(source_, line_, column_field(c), "not a finite number: '" + std::string(shown) + "'");
    sample(static_cast<Eigen::Index>(c)) = v;
  }
  return true;
}

}  // namespace isense::har
