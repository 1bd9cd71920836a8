// End-to-end tests of `isense pdr`: simulate → localize with the JSON contract, a
// recording without quaternions (AHRS path) and a foreign CSV through --columns, and
// one-line errors for bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "run_cli.hpp"

namespace {

namespace fs = std::filesystem;
using isense::testing::Outcome;

class PdrCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("isense_pdr_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Outcome run(const std::string& args) { return isense::testing::run_cli(args, dir_ / "scratch"); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

/// Copies a unit CSV keeping only the listed columns, renamed (a foreign vendor's log).
void rewrite_columns(const fs::path& in, const fs::path& out, const std::vector<std::pair<std::string, std::string>>& keep) {
  std::ifstream f(in);
  std::string line;
  std::getline(f, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  std::vector<std::size_t> idx;
  std::ofstream o(out);
  for (std::size_t k = 0; k < keep.size(); ++k) {
    idx.push_back(static_cast<std::size_t>(std::find(header.begin(), header.end(), keep[k].first) - header.begin()));
    o << (k ? ";" : "") << keep[k].second;
  }
  o << "\n";
  while (std::getline(f, line)) {
    std::vector<std::string> v;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) v.push_back(x);
    for (std::size_t k = 0; k < idx.size(); ++k) o << (k ? ";" : "") << v[idx[k]];
    o << "\n";
  }
}

TEST_F(PdrCli, SimulateLocalizeWithAndWithoutQuaternions) {
  Outcome r = run("--json pdr simulate --scenario exp1 --subject S4 --out " + path("walk"));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"left_foot.csv", "right_foot.csv", "left_knee.csv", "right_knee.csv", "chest.csv", "map.json", "truth.csv"})
    EXPECT_TRUE(fs::exists(dir_ / "walk" / f)) << f;
  r = run("--json pdr localize --in " + path("walk") + " --out " + path("path.csv"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["path_length_m"].get<double>(), 66.0, 0.5);
  EXPECT_LT(j["error_cm_per_m_with_updates"].get<double>(), j["error_cm_per_m_without_updates"].get<double>());
  EXPECT_GE(j["updates"].get<int>(), 3);
  EXPECT_GE(j["switches"].get<int>(), j["updates"].get<int>());
  EXPECT_TRUE(fs::exists(path("path.csv")));
  r = run("--json pdr localize --no-updates --in " + path("walk") + " --out " + path("zupt.csv"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["updates"].get<int>(), 0);

  // A single foot, no quaternions, a foreign header in g and °/s with semicolons: the
  // Madgwick filter (IMU only) and the foot's own heading do the work.
  fs::create_directories(dir_ / "foreign");
  rewrite_columns(dir_ / "walk" / "right_foot.csv", dir_ / "foreign" / "right_foot.csv",
                  {{"time", "T_s"}, {"ax", "AccX"}, {"ay", "AccY"}, {"az", "AccZ"}, {"gx", "GyrX"}, {"gy", "GyrY"}, {"gz", "GyrZ"}});
  r = run("--json pdr localize --in " + path("foreign") + " --map " + path("walk/map.json") + " --truth " + path("walk/truth.csv") +
          " --columns time=T_s,ax=AccX,ay=AccY,az=AccZ,gx=GyrX,gy=GyrY,gz=GyrZ --heading foot --out " + path("f.csv"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto f = nlohmann::json::parse(r.out);
  EXPECT_EQ(f["orientation_estimated"].size(), 1u);
  EXPECT_EQ(f["heading_unit"], "right_foot");
  EXPECT_LT(f["error_cm_per_m_with_updates"].get<double>(), 0.5);
}

TEST_F(PdrCli, BadInputGivesOneLineErrors) {
  Outcome r = run("pdr simulate --scenario exp99 --out " + path("x"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("scenario"), std::string::npos) << r.err;
  fs::create_directories(dir_ / "empty");
  std::ofstream(path("empty/map.json")) << R"({"switches": []})";
  r = run("pdr localize --in " + path("empty") + " --out " + path("p.csv"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("empty"), std::string::npos) << r.err;
  ASSERT_EQ(run("pdr simulate --scenario exp1 --out " + path("w")).code, 0);
  std::ofstream(path("w/map.json")) << R"({"switches": [{"type": "XX", "mean": [0, 0]}]})";
  r = run("pdr localize --in " + path("w") + " --out " + path("p.csv"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown switch type"), std::string::npos) << r.err;
  r = run("pdr localize --in " + path("w") + " --out " + path("p.csv") + " --heading sideways");
  EXPECT_EQ(r.code, 2);
}

}  // namespace
