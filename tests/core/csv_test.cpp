#include "isense/core/csv.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "isense/core/atomic_file.hpp"
#include "isense/core/error.hpp"

namespace isense::core {
namespace {

namespace fs = std::filesystem;

class CsvFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("isense_csv_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  /// Expects read_points_csv to throw InputError at `line` with a message naming file and line.
  void expect_error(const std::string& text, std::size_t line, const std::string& fragment) {
    const fs::path p = write("bad.csv", text);
    try {
      read_points_csv(p);
      FAIL() << "no error for: " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), p.string());
      EXPECT_EQ(e.line(), line);
      const std::string what = e.what();
      EXPECT_NE(what.find(p.string()), std::string::npos) << what;
      if (line > 0) {
        EXPECT_NE(what.find(":" + std::to_string(line) + ":"), std::string::npos) << what;
      }
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  }
  fs::path dir_;
};

TEST_F(CsvFiles, ReadsHeaderCommentsAndBlankLines) {
  const auto p = read_points_csv(write("a.csv", "# a map\nx,y\n\n1,2\n# mid\n3.5,-4e-3\n"));
  ASSERT_EQ(p.rows(), 2);
  ASSERT_EQ(p.cols(), 2);
  EXPECT_EQ(p(1, 0), 3.5);
  EXPECT_EQ(p(1, 1), -4e-3);
}

TEST_F(CsvFiles, ReadsHeaderlessThreeColumns) {
  const auto p = read_points_csv(write("a.csv", "1,2,3\r\n4,5,6\r\n"));
  ASSERT_EQ(p.rows(), 2);
  EXPECT_EQ(p(1, 2), 6);
}

TEST_F(CsvFiles, RoundTripIsExact) {
  PointSet p(3, 3);
  p << 0.1, 1.0 / 3, -2e-300, 1e300, 5, 6, 7, 8, 9;
  write_points_csv(dir_ / "out.csv", p);
  EXPECT_EQ(read_points_csv(dir_ / "out.csv"), p);
}

TEST_F(CsvFiles, RejectsWrongColumnCount) { expect_error("x,y\n1,2\n3,4,5\n", 3, "expected 2 columns"); }
TEST_F(CsvFiles, RejectsOneColumn) { expect_error("1\n2\n", 1, "2 (x,y) or 3"); }
TEST_F(CsvFiles, RejectsNonNumeric) { expect_error("x,y\n1,2\n3,abc\n", 3, "not a number"); }
TEST_F(CsvFiles, RejectsMixedFirstLineAsData) { expect_error("1,abc\n3,4\n", 1, "not a number"); }
TEST_F(CsvFiles, RejectsNaN) { expect_error("1,2\nnan,4\n", 2, "not finite"); }
TEST_F(CsvFiles, RejectsInfinity) { expect_error("1,2\n3,-inf\n", 2, "not finite"); }
TEST_F(CsvFiles, RejectsOverflow) { expect_error("1,2\n3,1e999\n", 2, "not finite"); }
TEST_F(CsvFiles, RejectsEmptyField) { expect_error("1,2\n3,\n", 2, "empty field"); }
TEST_F(CsvFiles, RejectsTrailingGarbage) { expect_error("1,2\n3,4x\n", 2, "not a number"); }
TEST_F(CsvFiles, RejectsEmptyFile) { expect_error("", 0, "empty"); }
TEST_F(CsvFiles, RejectsHeaderOnly) { expect_error("x,y\n# nothing\n", 0, "no data rows"); }

TEST_F(CsvFiles, RejectsMissingFile) {
  try {
    read_points_csv(dir_ / "missing.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.csv"), std::string::npos);
  }
}

TEST_F(CsvFiles, AtomicWriteLeavesNoTemporaryAndKeepsOldFileOnFailure) {
  const fs::path p = dir_ / "sub" / "f.txt";
  write_file_atomic(p, "first");
  EXPECT_THROW(write_file_atomic(p, [](std::ostream& out) {
    out << "partial";
    throw std::runtime_error("writer failed");
  }), std::runtime_error);
  std::ifstream in(p);
  std::string s;
  in >> s;
  EXPECT_EQ(s, "first");
  int files = 0;
  for (const auto& e : fs::directory_iterator(p.parent_path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(ParseDouble, AcceptsSignsAndExponents) {
  EXPECT_EQ(parse_double("+1.5", "f", 1, "x"), 1.5);
  EXPECT_EQ(parse_double(" -5.8e-05 ", "f", 1, "x"), -5.8e-05);
  EXPECT_EQ(parse_double("-0", "f", 1, "x"), 0.0);
}

}  // namespace
}  // namespace isense::core
