// Streaming activity recognition: sliding-window labels agree with predict_segments, the
// stream line parser's header/blank/delimiter/error rules, and run_har_stream on a file,
// read once and followed (`tail -f`) while a writer appends, partial lines included.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "har_stream.hpp"
#include "isense/core/error.hpp"
#include "isense/har/dataset.hpp"
#include "isense/har/model_file.hpp"
#include "isense/har/streaming.hpp"

namespace isense::har {
namespace {

namespace fs = std::filesystem;

// Three segments of different activities, fed back-to-back.
constexpr std::size_t kPicks[] = {0, 130, 290};

class StreamingTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    data_ = std::make_unique<Dataset>(load_dataset(embedded_data_path()));
    model_ = std::make_unique<TrainedModel>(train_model(*data_, "knn", PipelineOptions{}, ClassifierOptions{}));
  }
  static void TearDownTestSuite() {
    model_.reset();
    data_.reset();
  }
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("isense_har_stream_") + info->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static const Segment& seg(std::size_t i) { return data_->signals.at(i); }
  static Prediction predict(const Segment& s) { return predict_segments(*model_, {s}, {"s"}).front(); }
  /// The picked segments stacked: 375 × 45.
  static Eigen::MatrixXd stacked() {
    Eigen::MatrixXd all(3 * kSamplesPerSegment, kNumChannels);
    for (int k = 0; k < 3; ++k) all.middleRows(k * kSamplesPerSegment, kSamplesPerSegment) = seg(kPicks[k]);
    return all;
  }
  /// One text line per row, shortest round-trip numbers, so parsing gives the same doubles.
  static std::string rows_text(const Eigen::MatrixXd& m, const std::string& delim = ",") {
    std::string s;
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      for (Eigen::Index j = 0; j < m.cols(); ++j) s += (j ? delim : "") + fmt::format("{}", m(i, j));
      s += '\n';
    }
    return s;
  }
  static std::string header() {
    std::string h;
    for (int c = 0; c < kNumChannels; ++c) h += (c ? "," : "") + channel_name(c);
    return h + '\n';
  }
  static std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream is(text);
    for (std::string l; std::getline(is, l);) out.push_back(l);
    return out;
  }

  static std::unique_ptr<Dataset> data_;
  static std::unique_ptr<TrainedModel> model_;
  fs::path dir_;
};

std::unique_ptr<Dataset> StreamingTest::data_;
std::unique_ptr<TrainedModel> StreamingTest::model_;

TEST_F(StreamingTest, OneSegmentGivesOneLabelEqualToPredictSegments) {
  ASSERT_EQ(data_->size(), 304u);
  StreamClassifier sc(*model_);
  const Segment& s = seg(kPicks[1]);
  std::vector<StreamLabel> labels;
  for (Eigen::Index i = 0; i < s.rows(); ++i)
    if (auto l = sc.push(s.row(i))) labels.push_back(*l);
  EXPECT_EQ(sc.samples(), kSamplesPerSegment);
  ASSERT_EQ(labels.size(), 1u);
  const Prediction p = predict(s);
  EXPECT_EQ(labels[0].sample_index, 124);
  EXPECT_DOUBLE_EQ(labels[0].time_s, 5.0);
  EXPECT_EQ(labels[0].label, p.label);
  EXPECT_DOUBLE_EQ(labels[0].score, p.score);
  EXPECT_EQ(labels[0].name, model_->class_names.at(static_cast<std::size_t>(p.label)));
}

TEST_F(StreamingTest, BackToBackSegmentsGiveOneLabelPerSecond) {
  const Eigen::MatrixXd all = stacked();
  StreamClassifier sc(*model_);
  std::vector<StreamLabel> labels;
  for (Eigen::Index i = 0; i < all.rows(); ++i)
    if (auto l = sc.push(all.row(i))) labels.push_back(*l);
  ASSERT_EQ(labels.size(), 11u);
  for (std::size_t k = 0; k < labels.size(); ++k) {
    EXPECT_EQ(labels[k].sample_index, 124 + 25 * static_cast<long long>(k));
    EXPECT_DOUBLE_EQ(labels[k].time_s, (labels[k].sample_index + 1) / kSampleRateHz);
  }
  for (int k = 0; k < 3; ++k) {  // windows at 124, 249, 374 are the segments themselves
    const Prediction p = predict(seg(kPicks[k]));
    EXPECT_EQ(labels[5 * static_cast<std::size_t>(k)].label, p.label) << k;
    EXPECT_DOUBLE_EQ(labels[5 * static_cast<std::size_t>(k)].score, p.score) << k;
  }
  // A straddling window (samples 50..174) is unrolled from the ring in time order.
  const Prediction mid = predict(all.middleRows(50, kSamplesPerSegment));
  EXPECT_EQ(labels[2].label, mid.label);
  EXPECT_DOUBLE_EQ(labels[2].score, mid.score);
}

TEST_F(StreamingTest, HopAndSampleChecks) {
  EXPECT_THROW(StreamClassifier(*model_, 0), std::invalid_argument);
  StreamClassifier hop50(*model_, 50);
  int n = 0;
  const Eigen::MatrixXd all = stacked();
  for (Eigen::Index i = 0; i < all.rows(); ++i) n += hop50.push(all.row(i)).has_value();
  EXPECT_EQ(n, 6);  // samples 124, 174, ..., 374

  StreamClassifier sc(*model_);
  EXPECT_THROW(sc.push(Eigen::RowVectorXd::Zero(44)), std::invalid_argument);
  Eigen::RowVectorXd bad = Eigen::RowVectorXd::Zero(kNumChannels);
  bad(3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(sc.push(bad), std::invalid_argument);
  bad(3) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(sc.push(bad), std::invalid_argument);
  EXPECT_EQ(sc.samples(), 0);  // rejected samples are not consumed
}

/// Expects parse() to throw an InputError for `line` (line number `lineno`) whose field
/// and message contain `field`.
void expect_input_error(StreamLineParser& p, const std::string& line, std::size_t lineno, const std::string& field) {
  Eigen::RowVectorXd s;
  try {
    p.parse(line, s);
    ADD_FAILURE() << "no error for: " << line.substr(0, 40);
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.file(), "live.csv");
    EXPECT_EQ(e.line(), lineno);
    EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("live.csv:" + std::to_string(lineno)), std::string::npos) << e.what();
  }
}

std::string numbers(int n, const std::string& delim, double base = 0.5) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? delim : "") + fmt::format("{}", base + i);
  return s;
}

TEST_F(StreamingTest, ParserSkipsHeaderAndBlankLines) {
  StreamLineParser p("live.csv");
  Eigen::RowVectorXd s;
  EXPECT_FALSE(p.parse("", s));
  EXPECT_FALSE(p.parse("   \r", s));
  EXPECT_FALSE(p.parse(header(), s));
  ASSERT_TRUE(p.parse(numbers(45, ",") + "\r", s));
  ASSERT_EQ(s.size(), kNumChannels);
  EXPECT_DOUBLE_EQ(s(0), 0.5);
  EXPECT_DOUBLE_EQ(s(44), 44.5);
  EXPECT_FALSE(p.parse("", s));
  EXPECT_TRUE(p.parse(" " + numbers(45, " , ", -3) + " ", s));  // blanks around fields
  EXPECT_DOUBLE_EQ(s(0), -3);
  EXPECT_EQ(p.line(), 6u);
  // Only the first non-blank line may be a header.
  expect_input_error(p, header(), 7, "column 1");
}

TEST_F(StreamingTest, ParserRejectsBadFieldsNamingLineAndColumn) {
  StreamLineParser p("live.csv");
  Eigen::RowVectorXd s;
  ASSERT_TRUE(p.parse(numbers(45, ","), s));
  expect_input_error(p, numbers(44, ","), 2, "column 45");
  expect_input_error(p, numbers(46, ","), 3, "column 46");
  std::string abc = numbers(45, ",");
  abc.replace(abc.find(",2.5,"), 5, ",abc,");
  expect_input_error(p, abc, 4, "column 3");
  std::string nan = numbers(45, ",");
  nan.replace(nan.find(",4.5,"), 5, ",NaN,");
  expect_input_error(p, nan, 5, "column 5");
  std::string inf = numbers(45, ",");
  inf.replace(0, 3, "-inf");
  expect_input_error(p, inf, 6, "column 1");
  std::string empty = numbers(45, ",");
  empty.replace(empty.find(",1.5,"), 5, ",,");
  expect_input_error(p, empty, 7, "column 2");
  expect_input_error(p, numbers(45, ",") + ",", 8, "column 46");  // trailing delimiter
  EXPECT_TRUE(p.parse(numbers(45, ","), s));                     // still usable afterwards
}

TEST_F(StreamingTest, ParserDetectsTheDelimiterOnceFromTheFirstDataLine) {
  Eigen::RowVectorXd s;
  for (const std::string d : {",", ";", "\t", " ", "   \t "}) {
    StreamLineParser p("live.csv");
    ASSERT_TRUE(p.parse(numbers(45, d), s)) << '[' << d << ']';
    EXPECT_DOUBLE_EQ(s(44), 44.5);
  }
  {  // a header with other separators does not decide the data's delimiter
    StreamLineParser p("live.csv");
    EXPECT_FALSE(p.parse("time acc gyro", s));
    EXPECT_TRUE(p.parse(numbers(45, ";"), s));
    expect_input_error(p, numbers(45, ","), 3, "column");  // one field under ';'
  }
  {  // mixed delimiters on a line are not accepted
    StreamLineParser p("live.csv");
    EXPECT_TRUE(p.parse(numbers(45, ","), s));
    std::string mixed = numbers(45, ",");
    mixed.replace(mixed.find(",10.5,"), 6, ";10.5;");
    expect_input_error(p, mixed, 2, "column");
  }
}

TEST_F(StreamingTest, RunOnAFileWritesOneLinePerSecond) {
  std::string text = header() + rows_text(stacked());
  text.pop_back();  // a last line without '\n' still counts
  const fs::path f = dir_ / "live.csv";
  std::ofstream(f, std::ios::binary) << text;

  std::ostringstream plain;
  cli::run_har_stream(*model_, f.string(), false, 0, false, plain);
  const auto lines = lines_of(plain.str());
  ASSERT_EQ(lines.size(), 11u);
  const Prediction p0 = predict(seg(kPicks[0]));
  const std::string name0 = model_->class_names.at(static_cast<std::size_t>(p0.label));
  EXPECT_EQ(lines[0], fmt::format("  5.00 s  A{} {} (score {:.2f})", p0.label + 1, name0, p0.score));
  EXPECT_EQ(lines[10].substr(0, 9), " 15.00 s ");

  std::ostringstream json;
  cli::run_har_stream(*model_, f.string(), false, 0, true, json);
  const auto jl = lines_of(json.str());
  ASSERT_EQ(jl.size(), 11u);
  for (std::size_t k = 0; k < jl.size(); ++k) {
    const auto j = nlohmann::json::parse(jl[k]);
    EXPECT_EQ(j.at("sample").get<long long>(), 124 + 25 * static_cast<long long>(k));
    EXPECT_DOUBLE_EQ(j.at("time_s").get<double>(), 5.0 + static_cast<double>(k));
  }
  const auto j0 = nlohmann::json::parse(jl[0]);
  EXPECT_EQ(jl[0].substr(0, 10), "{\"time_s\":");  // documented key order
  EXPECT_EQ(j0.at("activity").get<int>(), p0.label + 1);
  EXPECT_EQ(j0.at("name").get<std::string>(), name0);
  EXPECT_DOUBLE_EQ(j0.at("score").get<double>(), p0.score);
}

TEST_F(StreamingTest, RunRejectsShortStreamsMissingFilesAndBadLines) {
  const fs::path shortf = dir_ / "short.csv";
  std::ofstream(shortf, std::ios::binary) << rows_text(seg(0).topRows(124));
  std::ostringstream out;
  try {
    cli::run_har_stream(*model_, shortf.string(), false, 0, false, out);
    ADD_FAILURE() << "no error for 124 samples";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.file(), shortf.string());
    EXPECT_NE(e.reason().find("fewer than 125 samples"), std::string::npos);
  }
  EXPECT_TRUE(out.str().empty());
  EXPECT_THROW(cli::run_har_stream(*model_, (dir_ / "absent.csv").string(), false, 0, false, out),
               core::InputError);

  const fs::path bad = dir_ / "bad.csv";
  std::ofstream(bad, std::ios::binary) << header() << rows_text(seg(0).topRows(3)) << numbers(44, ",") << '\n';
  try {
    cli::run_har_stream(*model_, bad.string(), false, 0, false, out);
    ADD_FAILURE() << "no error for a 44-field line";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.line(), 5u);
    EXPECT_EQ(e.field(), "column 45");
  }
}

TEST_F(StreamingTest, FollowModeReadsAGrowingFileIncludingPartialLines) {
  const std::string text = header() + rows_text(stacked());
  const fs::path f = dir_ / "live.csv";
  // Chunk boundaries: some inside a row, some at a row's end.
  const std::size_t cuts[] = {text.size() / 7, text.size() / 3 + 11, text.size() / 2, (text.size() * 4) / 5 + 3,
                              text.size()};
  ASSERT_NE(text[cuts[0] - 1], '\n');
  std::ofstream(f, std::ios::binary) << text.substr(0, cuts[0]);  // exists before the reader opens it

  std::thread writer([&] {
    std::ofstream os(f, std::ios::binary | std::ios::app);
    std::size_t at = cuts[0];
    for (std::size_t k = 1; k < std::size(cuts); ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(150));  // longer than a poll
      os << text.substr(at, cuts[k] - at);
      os.flush();
      at = cuts[k];
    }
  });
  std::ostringstream out;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    cli::run_har_stream(*model_, f.string(), true, 0.5, true, out);
  } catch (...) {
    writer.join();
    throw;
  }
  writer.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 11u) << out.str();
  for (std::size_t k = 0; k < lines.size(); ++k)
    EXPECT_EQ(nlohmann::json::parse(lines[k]).at("sample").get<long long>(), 124 + 25 * static_cast<long long>(k));
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(nlohmann::json::parse(lines[5 * static_cast<std::size_t>(k)]).at("activity").get<int>(),
              predict(seg(kPicks[k])).label + 1);
  // 4 chunks at 150 ms, then 0.5 s idle: it waited for the writer and then stopped.
  EXPECT_GE(seconds, 0.6 + 0.5 - 0.05);
  EXPECT_LT(seconds, 3.0);
}

}  // namespace
}  // namespace isense::har
