#pragma once
/// Streaming activity recognition: a live 45-channel IMU stream at 25 Hz is classified
/// with a sliding 5-s window (125 samples), one label per hop (default 25 samples = 1 s)
/// once the first window is full. Plus a tolerant line parser for such streams.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "isense/har/dataset.hpp"
#include "isense/har/model_file.hpp"

namespace isense::har {

struct StreamLabel {
  long long sample_index = 0;  ///< index of the window's last sample, 0-based
  double time_s = 0;           ///< (sample_index + 1) / kSampleRateHz
  int label = -1;              ///< 0-based activity; -1 = unclassified (ANN rule)
  std::string name;            ///< the model's class name, or "unclassified"
  double score = 0;            ///< the classifier's score of `label`
};

/// Keeps the last kSamplesPerSegment samples in a ring buffer; samples are copied, never
/// allocated per push. The model must outlive the classifier.
class StreamClassifier {
 public:
  /// Throws std::invalid_argument for hop < 1 or a model without a classifier.
  explicit StreamClassifier(const TrainedModel& model, int hop = 25);
  /// Feeds one sample (kNumChannels values); returns a label when a window completes at a
  /// hop (samples 125, 125 + hop, ...). Throws std::invalid_argument if the sample has
  /// ≠ 45 values or a non-finite value (the sample is then not consumed).
  std::optional<StreamLabel> push(const Eigen::Ref<const Eigen::RowVectorXd>& sample);
  /// Samples consumed so far.
  long long samples() const { return count_; }

 private:
  const TrainedModel& model_;
  int hop_;
  long long count_ = 0;
  Eigen::MatrixXd ring_;             // kSamplesPerSegment × kNumChannels; row = count % 125
  std::vector<Segment> window_;      // one segment in time order, reused for every window
  std::vector<std::string> source_;  // predict_segments' source name, reused
};

/// Parses the lines of a stream into samples. The delimiter (tab, else semicolon, else
/// comma, else runs of blanks) is detected once from the first data line.
class StreamLineParser {
 public:
  /// `source_name` names the stream in errors (a path or "<stdin>").
  explicit StreamLineParser(std::string source_name);
  /// Returns true and fills `sample` (resized to kNumChannels) for a data line; false for
  /// a blank line or (first non-blank line only) a header whose fields are not all
  /// numbers. Throws core::InputError(source, line, "column N", reason) for a field count
  /// other than kNumChannels or a non-numeric / non-finite field. Lines are counted from
  /// 1 over every call; a trailing '\r' is ignored.
  bool parse(const std::string& line, Eigen::RowVectorXd& sample);
  std::size_t line() const { return line_; }  ///< lines seen so far

 private:
  std::string source_;
  std::size_t line_ = 0;
  bool seen_first_ = false;  // the first non-blank line (the only one that may be a header)
  char delim_ = 0;           // 0 = not yet detected; ' ' = runs of blanks
  std::vector<std::string_view> fields_;
};

}  // namespace isense::har
