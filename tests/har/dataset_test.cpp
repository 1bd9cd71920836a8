// Loading the Daily and Sports Activities data: every layout, the embedded subset, the
// full data (when present) and every kind of bad input the loader must name.
#include "isense/har/dataset.hpp"

#include <archive.h>
#include <archive_entry.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "isense/core/error.hpp"

namespace isense::har {
namespace {

namespace fs = std::filesystem;
using Members = std::vector<std::pair<std::string, std::string>>;  // name, bytes

const fs::path kFixtures = fs::path(ISENSE_TEST_DATA_DIR) / "har";

// --- synthetic segments, the formula of tests/data/har/make_dsa_mini.sh -------------

/// Expected cell (r, c) of the fixture file of activity a and subject p (both 1-based).
double mini_value(int a, int p, int r, int c) {
  const double frac = r / 1000.0;
  if (c == 0) return a * 100 + p + frac;
  return (c % 2 ? -1.0 : 1.0) * (c + frac);
}

/// The text of that file with `rows` rows of `cols` cells.
std::string mini_text(int a, int p, int rows = kSamplesPerSegment, int cols = kNumChannels) {
  std::string out;
  char cell[32];
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      std::snprintf(cell, sizeof cell, c == 44 ? "%.5e" : "%.3f", mini_value(a, p, r, c % kNumChannels));
      out += (c ? "," : "") + std::string(cell);
    }
    out += '\n';
  }
  return out;
}

std::string mini_name(int a, int p, int s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "a%02d/p%d/s%02d.txt", a, p, s);
  return buf;
}

/// The fixture grid: activities a01, a19 x subjects p1, p8 x segment s60.
Members mini_members(const std::string& prefix = "") {
  Members m;
  for (int a : {1, 19})
    for (int p : {1, 8}) m.emplace_back(prefix + mini_name(a, p, 60), mini_text(a, p));
  return m;
}

/// Replaces line `line` (1-based) of `text` with `replacement` (no newline).
std::string replace_line(const std::string& text, int line, const std::string& replacement) {
  std::size_t begin = 0;
  for (int i = 1; i < line; ++i) begin = text.find('\n', begin) + 1;
  const std::size_t end = text.find('\n', begin);
  return text.substr(0, begin) + replacement + text.substr(end);
}

// --- temporary files and archives -----------------------------------------------------

class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("isense-har-data-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void write_file(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

void write_tree(const fs::path& root, const Members& members) {
  for (const auto& [name, bytes] : members) write_file(root / name, bytes);
}

enum class Format { kTarXz, kZip, kTar };

/// Writes `members` with libarchive (independent of the reader under test).
void write_archive(const fs::path& path, const Members& members, Format format) {
  archive* a = archive_write_new();
  if (format == Format::kZip) {
    archive_write_set_format_zip(a);
  } else {
    archive_write_set_format_gnutar(a);
    if (format == Format::kTarXz) archive_write_add_filter_xz(a);
  }
  ASSERT_EQ(archive_write_open_filename(a, path.c_str()), ARCHIVE_OK) << archive_error_string(a);
  for (const auto& [name, bytes] : members) {
    archive_entry* e = archive_entry_new();
    archive_entry_set_pathname(e, name.c_str());
    const bool dir = !name.empty() && name.back() == '/';
    archive_entry_set_filetype(e, dir ? AE_IFDIR : AE_IFREG);
    archive_entry_set_perm(e, dir ? 0755 : 0644);
    archive_entry_set_size(e, dir ? 0 : static_cast<la_int64_t>(bytes.size()));
    ASSERT_EQ(archive_write_header(a, e), ARCHIVE_OK) << archive_error_string(a);
    if (!dir) archive_write_data(a, bytes.data(), bytes.size());
    archive_entry_free(e);
  }
  archive_write_close(a);
  archive_write_free(a);
}

// --- assertions -----------------------------------------------------------------------

/// Runs `load`, expects an InputError whose file contains `file` and whose line is
/// `line`, and whose one-line message names both.
void expect_input_error(const std::function<void()>& load, const std::string& file, std::size_t line,
                        const std::string& field = "") {
  try {
    load();
    ADD_FAILURE() << "no InputError; expected one naming " << file << ":" << line;
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(e.file().find(file), std::string::npos) << what;
    EXPECT_EQ(e.line(), line) << what;
    EXPECT_NE(what.find(file), std::string::npos) << what;
    if (line > 0) {
      EXPECT_NE(what.find(file + ":" + std::to_string(line) + ":"), std::string::npos) << what;
    }
    if (!field.empty()) {
      EXPECT_EQ(e.field(), field) << what;
    }
    EXPECT_EQ(what.find('\n'), std::string::npos) << "message must be one line: " << what;
  }
}

/// The fixture grid, loaded from any layout, must be the formula.
void expect_mini_grid(const Dataset& d, const std::string& source_prefix) {
  ASSERT_EQ(d.size(), 4u);
  const std::vector<std::pair<int, int>> labels = {{1, 1}, {1, 8}, {19, 1}, {19, 8}};
  for (std::size_t i = 0; i < d.size(); ++i) {
    const auto [a, p] = labels[i];
    EXPECT_EQ(d.activity[i], a - 1);
    EXPECT_EQ(d.subject[i], p - 1);
    EXPECT_EQ(d.segment[i], 59);
    EXPECT_EQ(d.source[i], source_prefix + mini_name(a, p, 60));
    ASSERT_EQ(d.signals[i].rows(), kSamplesPerSegment);
    ASSERT_EQ(d.signals[i].cols(), kNumChannels);
    for (int r : {0, 1, 62, 124})
      for (int c : {0, 1, 2, 43, 44}) EXPECT_DOUBLE_EQ(d.signals[i](r, c), mini_value(a, p, r, c)) << r << "," << c;
  }
}

// --- the layouts ----------------------------------------------------------------------

TEST(LoadDataset, DirectoryLayout) {
  TempDir dir;
  write_tree(dir.path(), mini_members());
  write_file(dir.path() / "README.md", "not data\n");
  write_file(dir.path() / ".DS_Store", "junk");
  expect_mini_grid(load_dataset(dir.path()), dir.path().string() + "/");
}

TEST(LoadDataset, DirectoryUnderData) {
  TempDir dir;
  write_tree(dir.path(), mini_members("data/"));
  expect_mini_grid(load_dataset(dir.path()), dir.path().string() + "/data/");
}

TEST(LoadDataset, TarXzFixture) {
  const fs::path archive = kFixtures / "dsa-mini.tar.xz";
  expect_mini_grid(load_dataset(archive), archive.string() + "!");
}

TEST(LoadDataset, ZipFixtureWithDataFolder) {
  const fs::path archive = kFixtures / "dsa-mini.zip";
  expect_mini_grid(load_dataset(archive), archive.string() + "!data/");
}

TEST(LoadDataset, PlainTarWithNonDataMembers) {
  TempDir dir;
  Members m = mini_members("./");
  m.insert(m.begin(), {"./a01/", ""});
  m.emplace_back("README", "about");
  m.emplace_back("LICENSE.txt", "CC BY 4.0");
  m.emplace_back(".DS_Store", "x");
  m.emplace_back("__MACOSX/a01/._s60.txt", "x");
  m.emplace_back("derived.csv", "1,2,3\n");
  const fs::path archive = dir.path() / "mini.tar";
  write_archive(archive, m, Format::kTar);
  expect_mini_grid(load_dataset(archive), archive.string() + "!./");
}

TEST(LoadDataset, FiltersSubjectsAndActivities) {
  const fs::path archive = kFixtures / "dsa-mini.tar.xz";
  const Dataset p8 = load_dataset(archive, {.subjects = {7}, .activities = {}});
  ASSERT_EQ(p8.size(), 2u);
  EXPECT_EQ(p8.subject, (std::vector<int>{7, 7}));
  EXPECT_EQ(p8.activity, (std::vector<int>{0, 18}));
  const Dataset a19 = load_dataset(archive, {.subjects = {}, .activities = {18}});
  EXPECT_EQ(a19.subject, (std::vector<int>{0, 7}));
  EXPECT_EQ(a19.activity, (std::vector<int>{18, 18}));
}

TEST(LoadDataset, RejectsOutOfRangeOptions) {
  const fs::path archive = kFixtures / "dsa-mini.tar.xz";
  EXPECT_THROW(load_dataset(archive, {.subjects = {8}, .activities = {}}), core::OptionError);
  EXPECT_THROW(load_dataset(archive, {.subjects = {}, .activities = {-1}}), core::OptionError);
}

TEST(LoadDataset, RequestedButAbsentIsAnError) {
  const fs::path archive = kFixtures / "dsa-mini.tar.xz";
  expect_input_error([&] { load_dataset(archive, {.subjects = {2}, .activities = {}}); }, archive.string(), 0);
  expect_input_error([&] { load_dataset(archive, {.subjects = {}, .activities = {4}}); }, archive.string(), 0);
}

/// A directory of per-subject archives p1.tar.xz, p8.tar.xz (the ../shared layout).
class SubjectArchives : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int p : {1, 8}) {
      Members m;
      for (int a : {1, 19}) m.emplace_back(mini_name(a, p, 60), mini_text(a, p));
      write_archive(dir.path() / ("p" + std::to_string(p) + ".tar.xz"), m, Format::kTarXz);
    }
    write_file(dir.path() / "README.md", "about\n");
    write_file(dir.path() / "SHA256SUMS", "sums\n");
  }
  TempDir dir;
};

TEST_F(SubjectArchives, LoadsAll) {
  const Dataset d = load_dataset(dir.path());
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d.source[1], (dir.path() / "p8.tar.xz").string() + "!a01/p8/s60.txt");
  for (std::size_t i = 0; i < d.size(); ++i)
    EXPECT_DOUBLE_EQ(d.signals[i](0, 0), mini_value(d.activity[i] + 1, d.subject[i] + 1, 0, 0));
}

TEST_F(SubjectArchives, ReadsOnlyTheRequestedSubjects) {
  write_file(dir.path() / "p1.tar.xz", "not an archive");  // would fail if it were read
  const Dataset d = load_dataset(dir.path(), {.subjects = {7}, .activities = {}});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d.subject, (std::vector<int>{7, 7}));
  expect_input_error([&] { load_dataset(dir.path(), {.subjects = {0}, .activities = {}}); },
                     (dir.path() / "p1.tar.xz").string(), 0);
}

TEST_F(SubjectArchives, MissingSubjectArchive) {
  expect_input_error([&] { load_dataset(dir.path(), {.subjects = {2}, .activities = {}}); },
                     (dir.path() / "p3.tar.xz").string(), 0);
}

TEST_F(SubjectArchives, ForeignSubjectInsideAnArchive) {
  write_archive(dir.path() / "p1.tar.xz", {{mini_name(1, 2, 60), mini_text(1, 2)}}, Format::kTarXz);
  expect_input_error([&] { load_dataset(dir.path()); }, (dir.path() / "p1.tar.xz").string() + "!a01/p2/s60.txt", 0);
}

// --- the shipped and the full data ------------------------------------------------------

TEST(LoadDataset, EmbeddedSubset) {
  const fs::path path = embedded_data_path();
  ASSERT_TRUE(fs::exists(path)) << path;
  const Dataset d = load_dataset(path);
  ASSERT_EQ(d.size(), static_cast<std::size_t>(kNumActivities * kNumSubjects * 2));
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_EQ(d.activity[i], static_cast<int>(i / 16));
    EXPECT_EQ(d.subject[i], static_cast<int>(i / 2 % 8));
    EXPECT_EQ(d.segment[i], i % 2 ? 30 : 0);  // s01 and s31
  }
  EXPECT_EQ(d.source[0], path.string() + "!a01/p1/s01.txt");
  EXPECT_DOUBLE_EQ(d.signals[0](0, 0), 8.1305);  // README: a01/p1/s01.txt begins 8.1305,1.0349,...
  EXPECT_DOUBLE_EQ(d.signals[0](0, 1), 1.0349);
  EXPECT_DOUBLE_EQ(d.signals[0](0, 8), 0.1573);
}

TEST(LoadDataset, FullDataSubjectOne) {
  const fs::path full = full_data_path();
  if (full.empty())
    GTEST_SKIP() << "full Daily and Sports Activities data not found (set $ISENSE_DSA_DIR or put "
                    "it in ../shared/data/daily-sports-activities)";
  const auto start = std::chrono::steady_clock::now();
  const Dataset d = load_dataset(full, {.subjects = {0}, .activities = {}});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(d.size(), static_cast<std::size_t>(kNumActivities * kSegmentsPerRecording));
  for (std::size_t i = 0; i < d.size(); ++i) {
    ASSERT_EQ(d.subject[i], 0);
    ASSERT_EQ(d.activity[i], static_cast<int>(i / 60));
    ASSERT_EQ(d.segment[i], static_cast<int>(i % 60));
  }
  EXPECT_DOUBLE_EQ(d.signals[0](0, 0), 8.1305);
  EXPECT_NE(d.source[0].find("p1.tar.xz!a01/p1/s01.txt"), std::string::npos) << d.source[0];
  std::printf("[ info ] loaded subject 1 (%zu segments) in %.2f s\n", d.size(), seconds);
}

// --- bad contents: every one named by file, line and column ------------------------------

struct BadContent {
  const char* label;
  std::function<std::string()> text;  // the bad a01/p1/s60.txt
  std::size_t line;
  const char* field;
};

std::string with_cell(int line, int col, const std::string& cell) {
  const std::string good = mini_text(1, 1);
  std::string row;
  char buf[32];
  for (int c = 0; c < kNumChannels; ++c) {
    std::snprintf(buf, sizeof buf, "%.3f", mini_value(1, 1, line - 1, c));
    row += (c ? "," : "") + (c + 1 == col ? cell : std::string(buf));
  }
  return replace_line(good, line, row);
}

const std::vector<BadContent>& bad_contents() {
  static const std::vector<BadContent> cases = {
      {"rows124", [] { return mini_text(1, 1, 124); }, 125, ""},
      {"rows126", [] { return mini_text(1, 1, 126); }, 126, ""},
      {"cols44", [] { return replace_line(mini_text(1, 1), 7, mini_text(1, 1, 1, 44).substr(0, mini_text(1, 1, 1, 44).size() - 1)); }, 7, "column 45"},
      {"cols46", [] { return replace_line(mini_text(1, 1), 9, mini_text(1, 1, 1, 46).substr(0, mini_text(1, 1, 1, 46).size() - 1)); }, 9, "column 46"},
      {"cols46LastRow", [] { return mini_text(1, 1, 124) + mini_text(1, 1, 1, 46); }, 125, "column 46"},
      {"nonNumeric", [] { return with_cell(3, 7, "abc"); }, 3, "column 7"},
      {"trailingGarbage", [] { return with_cell(11, 12, "1.5x"); }, 11, "column 12"},
      {"emptyCell", [] { return with_cell(12, 20, ""); }, 12, "column 20"},
      {"nan", [] { return with_cell(4, 2, "NaN"); }, 4, "column 2"},
      {"inf", [] { return with_cell(5, 10, "inf"); }, 5, "column 10"},
      {"minusInf", [] { return with_cell(6, 45, "-inf"); }, 6, "column 45"},
      {"overflow", [] { return with_cell(8, 1, "1e999"); }, 8, "column 1"},
      {"blankLineInside", [] { return replace_line(mini_text(1, 1), 50, ""); }, 50, ""},
      {"emptyFile", [] { return std::string(); }, 1, ""},
  };
  return cases;
}

class BadSegment : public ::testing::TestWithParam<BadContent> {};

TEST_P(BadSegment, InADirectory) {
  TempDir dir;
  Members m = mini_members();
  m[0].second = GetParam().text();
  write_tree(dir.path(), m);
  expect_input_error([&] { load_dataset(dir.path()); }, (dir.path() / "a01/p1/s60.txt").string(),
                     GetParam().line, GetParam().field);
}

TEST_P(BadSegment, InATarXz) {
  TempDir dir;
  Members m = mini_members();
  m[0].second = GetParam().text();
  write_archive(dir.path() / "bad.tar.xz", m, Format::kTarXz);
  expect_input_error([&] { load_dataset(dir.path() / "bad.tar.xz"); },
                     (dir.path() / "bad.tar.xz").string() + "!a01/p1/s60.txt", GetParam().line, GetParam().field);
}

TEST_P(BadSegment, InAZip) {
  TempDir dir;
  Members m = mini_members("data/");
  m[0].second = GetParam().text();
  write_archive(dir.path() / "bad.zip", m, Format::kZip);
  expect_input_error([&] { load_dataset(dir.path() / "bad.zip"); },
                     (dir.path() / "bad.zip").string() + "!data/a01/p1/s60.txt", GetParam().line, GetParam().field);
}

TEST_P(BadSegment, AsASingleFile) {
  TempDir dir;
  write_file(dir.path() / "s.txt", GetParam().text());
  expect_input_error([&] { read_segment_file(dir.path() / "s.txt"); }, (dir.path() / "s.txt").string(),
                     GetParam().line, GetParam().field);
}

INSTANTIATE_TEST_SUITE_P(AllDefects, BadSegment, ::testing::ValuesIn(bad_contents()),
                         [](const auto& info) { return std::string(info.param.label); });

// --- bad layouts: named by file ---------------------------------------------------------

TEST(LoadDatasetLayout, MissingPath) {
  expect_input_error([] { load_dataset("/nonexistent/dsa.tar.xz"); }, "/nonexistent/dsa.tar.xz", 0);
}

TEST(LoadDatasetLayout, EmptyDirectory) {
  TempDir dir;
  expect_input_error([&] { load_dataset(dir.path()); }, dir.path().string(), 0);
}

TEST(LoadDatasetLayout, NotAnArchive) {
  TempDir dir;
  write_file(dir.path() / "x.tar.xz", "plain text, not xz");
  expect_input_error([&] { load_dataset(dir.path() / "x.tar.xz"); }, (dir.path() / "x.tar.xz").string(), 0);
}

TEST(LoadDatasetLayout, ForeignArchive) {
  TempDir dir;
  const fs::path archive = dir.path() / "foreign.zip";
  write_archive(archive, {{"images/", ""}, {"images/cat.png", "png"}, {"README", "x"}}, Format::kZip);
  expect_input_error([&] { load_dataset(archive); }, archive.string(), 0);
}

class StrayMember : public ::testing::TestWithParam<const char*> {};

TEST_P(StrayMember, IsAnErrorNamingIt) {
  TempDir dir;
  Members m = mini_members();
  m.emplace_back(GetParam(), mini_text(1, 1));
  const fs::path archive = dir.path() / "stray.tar.xz";
  write_archive(archive, m, Format::kTarXz);
  expect_input_error([&] { load_dataset(archive); }, archive.string() + "!" + GetParam(), 0);
  write_tree(dir.path() / "tree", m);
  expect_input_error([&] { load_dataset(dir.path() / "tree"); }, (dir.path() / "tree" / GetParam()).string(), 0);
}

INSTANTIATE_TEST_SUITE_P(BadNames, StrayMember,
                         ::testing::Values("a01/p9/s01.txt", "a20/p1/s01.txt", "a00/p1/s01.txt",
                                           "a01/p0/s01.txt", "a01/p1/s61.txt", "a01/p1/s00.txt",
                                           "a01/p1/s1.txt", "a1/p1/s01.txt", "a01/p1/s01.csv",
                                           "a01/s01.txt", "x/a01/p1/s01.txt", "notes.txt"),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

TEST(LoadDatasetLayout, IncompleteGridNamesTheMissingSegment) {
  TempDir dir;
  Members m = mini_members();
  m.pop_back();  // a19/p8/s60.txt
  const fs::path archive = dir.path() / "holes.tar.xz";
  write_archive(archive, m, Format::kTarXz);
  expect_input_error([&] { load_dataset(archive); }, archive.string() + "!a19/p8/s60.txt", 0);
}

TEST(LoadDatasetLayout, UnequalSegmentSetsNameTheMissingSegment) {
  TempDir dir;
  Members m = mini_members();
  m.emplace_back(mini_name(1, 1, 2), mini_text(1, 1));  // s02 only for a01/p1
  write_tree(dir.path(), m);
  expect_input_error([&] { load_dataset(dir.path()); }, (dir.path() / "a01/p8/s02.txt").string(), 0);
}

TEST(LoadDatasetLayout, DuplicateSegment) {
  TempDir dir;
  Members m = mini_members();
  m.emplace_back("data/" + mini_name(1, 1, 60), mini_text(1, 1));
  const fs::path archive = dir.path() / "dup.zip";
  write_archive(archive, m, Format::kZip);
  expect_input_error([&] { load_dataset(archive); }, archive.string() + "!", 0);
}

// --- single files -----------------------------------------------------------------------

TEST(ReadSegmentFile, AnyRowCountWhenNotRequired) {
  TempDir dir;
  write_file(dir.path() / "three.txt", mini_text(2, 3, 3));
  const Segment s = read_segment_file(dir.path() / "three.txt", false);
  ASSERT_EQ(s.rows(), 3);
  ASSERT_EQ(s.cols(), kNumChannels);
  EXPECT_DOUBLE_EQ(s(2, 0), mini_value(2, 3, 2, 0));
  EXPECT_DOUBLE_EQ(s(2, 44), mini_value(2, 3, 2, 44));
  write_file(dir.path() / "crlf.txt", "1,2\r\n");
  expect_input_error([&] { read_segment_file(dir.path() / "crlf.txt", false); },
                     (dir.path() / "crlf.txt").string(), 1, "column 3");
  expect_input_error([&] { read_segment_file(dir.path() / "missing.txt"); },
                     (dir.path() / "missing.txt").string(), 0);
}

TEST(ReadSegmentFile, AcceptsCrlfAndTrailingBlankLines) {
  TempDir dir;
  std::string text = mini_text(1, 1);
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  write_file(dir.path() / "s.txt", crlf + "\r\n\n");
  const Segment s = read_segment_file(dir.path() / "s.txt");
  EXPECT_EQ(s.rows(), kSamplesPerSegment);
  EXPECT_DOUBLE_EQ(s(124, 44), mini_value(1, 1, 124, 44));
}

TEST(ReadSegmentFile, FastDecimalPathEqualsFromChars) {
  // The parser's plain-decimal fast path must give the bits std::from_chars gives.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mag(-7.0, 3.0);
  std::uniform_int_distribution<int> fmt(0, 5), digits(0, 17);
  std::vector<std::string> cells = {"-0", "0", "0.0", "-0.000", "1.", ".5", "-.25", "9007199254740993",
                                    "0.1", "123456789012345", "1234567890123456", "0.30000000000000004",
                                    "-5.8e-05", "1E3", "000000000000000001.5"};
  char buf[64];
  while (cells.size() % kNumChannels != 0 || cells.size() < 45 * 400) {
    const double v = (rng() % 2 ? -1.0 : 1.0) * std::pow(10.0, mag(rng));
    const int d = digits(rng);
    switch (fmt(rng)) {
      case 0: std::snprintf(buf, sizeof buf, "%.*f", d, v); break;
      case 1: std::snprintf(buf, sizeof buf, "%.*g", d + 1, v); break;
      case 2: std::snprintf(buf, sizeof buf, "%.*e", d, v); break;
      case 3: std::snprintf(buf, sizeof buf, "%.5g", v); break;
      default: std::snprintf(buf, sizeof buf, "%.17g", v); break;
    }
    cells.emplace_back(buf);
  }
  std::string text;
  for (std::size_t i = 0; i < cells.size(); ++i) text += cells[i] + ((i + 1) % kNumChannels ? "," : "\n");
  TempDir dir;
  write_file(dir.path() / "many.txt", text);
  const Segment s = read_segment_file(dir.path() / "many.txt", false);
  ASSERT_EQ(static_cast<std::size_t>(s.size()), cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    double want = 0.0;
    std::from_chars(cells[i].data(), cells[i].data() + cells[i].size(), want);
    const double got = s(static_cast<Eigen::Index>(i / kNumChannels), static_cast<Eigen::Index>(i % kNumChannels));
    ASSERT_EQ(std::memcmp(&got, &want, sizeof got), 0) << cells[i] << ": " << got << " vs " << want;
  }
}

TEST(DatasetNames, ActivitiesAndChannels) {
  EXPECT_STREQ(kActivityNames[0], "sitting");
  EXPECT_STREQ(kActivityNames[1], "standing");
  EXPECT_STREQ(kActivityNames[18], "basketball");
  EXPECT_EQ(channel_name(0), "T.x-acc");
  EXPECT_EQ(channel_name(12), "RA.x-gyro");
  EXPECT_EQ(channel_name(34), "RL.y-mag");
  EXPECT_EQ(channel_name(44), "LL.z-mag");
  EXPECT_THROW(channel_name(45), core::OptionError);
  EXPECT_THROW(channel_name(-1), core::OptionError);
}

}  // namespace
}  // namespace isense::har
