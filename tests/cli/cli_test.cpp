// End-to-end tests of the isense binary: output, exit codes, one-line errors.
#include <gtest/gtest.h>

#include "run_cli.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using isense::testing::Outcome;

Outcome run(const std::string& args) { return isense::testing::run_cli(args, std::filesystem::temp_directory_path() / "isense_cli_scratch"); }

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("isense_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  /// An input error: exit 1, one line on stderr naming the file (and line when given).
  void expect_input_error(const std::string& args, const std::string& path, int line) {
    const Outcome r = run(args);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    if (line > 0) {
      EXPECT_NE(r.err.find(path + ":" + std::to_string(line) + ":"), std::string::npos) << r.err;
    }
  }
  fs::path dir_;
};

TEST_F(Cli, MapErrorPrintsTheHandComputedValue) {
  const auto p = file("P.csv", "x,y\n0,0\n1,0\n"), q = file("Q.csv", "x,y\n0,1\n");
  const Outcome r = run("map error " + p + " " + q + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["a_to_b"].get<double>(), (1 + std::sqrt(2.0)) / 2, 1e-12);
  EXPECT_NEAR(j["b_to_a"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["error"].get<double>(), (1 + (1 + std::sqrt(2.0)) / 2) / 2, 1e-12);
  const Outcome text = run("map error " + p + " " + q);
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("1.103553391"), std::string::npos) << text.out;
}

TEST_F(Cli, MapErrorPolylineOption) {
  const auto a = file("A.csv", "0.5,0.5\n"), sq = file("S.csv", "0,0\n1,0\n1,1\n0,1\n");
  const Outcome r = run("map error " + a + " " + sq + " --polyline-b --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["a_to_b"].get<double>(), 0.5, 1e-12);
}

TEST_F(Cli, InputErrorsExitOneWithFileAndLine) {
  const auto good = file("good.csv", "0,0\n");
  const auto cols = file("cols.csv", "x,y\n1,2\n1,2,3\n");
  expect_input_error("map error " + good + " " + cols, cols, 3);
  const auto text = file("text.csv", "1,2\n3,four\n");
  expect_input_error("map error " + text + " " + good, text, 2);
  const auto nan = file("nan.csv", "1,2\nnan,2\n");
  expect_input_error("map error " + good + " " + nan, nan, 2);
  const auto inf = file("inf.csv", "1,2\ninf,2\n");
  expect_input_error("map error " + good + " " + inf, inf, 2);
  const auto empty = file("empty.csv", "");
  expect_input_error("map error " + good + " " + empty, empty, 0);
  const std::string missing = (dir_ / "missing.csv").string();
  expect_input_error("map error " + good + " " + missing, missing, 0);
  const auto three = file("three.csv", "0,0,0\n");
  expect_input_error("map error " + good + " " + three, three, 0);
}

TEST_F(Cli, UsageErrorsExitTwo) {
  const auto good = file("good.csv", "0,0\n");
  for (const std::string& args : std::vector<std::string>{"", "map", "map error " + good, "map error a b --no-such-flag", "nosuchgroup",
                                 "--seed notanumber map error a b", "sonar"}) {
    const Outcome r = run(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
  }
}

TEST_F(Cli, HelpAndVersion) {
  Outcome r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("isense "), std::string::npos);
  for (const char* group : {"", "map", "sonar", "imu", "har", "pdr", "report", "demo"}) {
    r = run(std::string(group) + " --help");
    EXPECT_EQ(r.code, 0) << group;
    const std::string usage = *group ? std::string("Usage: isense ") + group + " " : "Usage: isense [OPTIONS]";
    EXPECT_NE(r.out.find(usage), std::string::npos) << group << ": " << r.out;
  }
}

}  // namespace
