#include "isense/pdr/recording_io.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "isense/core/error.hpp"
#include "isense/pdr/quaternion.hpp"

namespace isense::pdr {
namespace {

namespace fs = std::filesystem;
constexpr double kG = 9.80665;
constexpr double kDeg = std::numbers::pi / 180;

class UnitFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("isense_pdr_io_") + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  /// Reading `text` throws InputError naming this file, `line` and `field`.
  void expect_error(const std::string& text, std::size_t line, const std::string& field,
                    const UnitReadOptions& options = {}) {
    const fs::path p = write("bad.csv", text);
    try {
      read_unit_csv(p, BodyUnit::kChest, options);
      ADD_FAILURE() << "no error for:\n" << text;
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.file(), p.string()) << e.what();
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.field(), field) << e.what();
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    }
  }
  fs::path dir_;
};

double printed(double v) { return std::stod(fmt::format("{:.9g}", v)); }

/// A unit with jittered time stamps, mag and orientation when asked.
UnitRecording random_unit(bool mag, bool orientation) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n;
  UnitRecording u;
  u.unit = BodyUnit::kLeftFoot;
  const Eigen::Index rows = 50;
  u.time.resize(rows);
  u.accel.resize(rows, 3);
  u.gyro.resize(rows, 3);
  if (mag) u.mag.resize(rows, 3);
  double t = 1234.5;
  for (Eigen::Index k = 0; k < rows; ++k) {
    t += 0.01 + 0.002 * n(rng) / 3;
    u.time[k] = t;
    for (int c = 0; c < 3; ++c) {
      u.accel(k, c) = 9.81 * n(rng);
      u.gyro(k, c) = n(rng) / 3;
      if (mag) u.mag(k, c) = 0.4 * n(rng);
    }
    if (orientation) u.orientation.push_back(Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized());
  }
  return u;
}

TEST_F(UnitFiles, RoundTripOfTheSimulatorFormat) {
  for (const bool with : {true, false}) {
    const UnitRecording u = random_unit(with, with);
    const fs::path p = dir_ / "unit.csv";
    write_unit_csv(p, u);
    std::ifstream in(p);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, with ? "time,ax,ay,az,gx,gy,gz,mx,my,mz,qw,qx,qy,qz" : "time,ax,ay,az,gx,gy,gz");
    const UnitRecording r = read_unit_csv(p, BodyUnit::kLeftFoot);
    ASSERT_EQ(r.size(), u.size());
    EXPECT_EQ(r.unit, BodyUnit::kLeftFoot);
    EXPECT_EQ(r.has_mag(), with);
    EXPECT_EQ(r.has_orientation(), with);
    for (Eigen::Index k = 0; k < u.time.size(); ++k) {
      EXPECT_EQ(r.time[k], printed(u.time[k]));
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(r.accel(k, c), printed(u.accel(k, c)));
        EXPECT_EQ(r.gyro(k, c), printed(u.gyro(k, c)));
        if (with) {
          EXPECT_EQ(r.mag(k, c), printed(u.mag(k, c)));
        }
      }
      if (with) {
        const auto i = static_cast<std::size_t>(k);
        EXPECT_LT((r.orientation[i].coeffs() - u.orientation[i].coeffs()).norm(), 3e-9);
      }
    }
    // What was read is written again unchanged, bar the quaternions' renormalisation.
    const fs::path p2 = dir_ / "again.csv";
    write_unit_csv(p2, r);
    const UnitRecording r2 = read_unit_csv(p2, BodyUnit::kLeftFoot);
    EXPECT_EQ(r2.time, r.time);
    EXPECT_EQ(r2.accel, r.accel);
    EXPECT_EQ(r2.gyro, r.gyro);
  }
}

TEST_F(UnitFiles, WritingRejectsAnInvalidUnitAndTimesTooCloseToPrint) {
  UnitRecording u = random_unit(false, false);
  u.time[3] = u.time[2];
  EXPECT_THROW(write_unit_csv(dir_ / "x.csv", u), std::invalid_argument);
  u = random_unit(false, false);
  u.time[1] = u.time[0] + 1e-9;
  EXPECT_THROW(write_unit_csv(dir_ / "x.csv", u), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir_ / "x.csv"));
}

TEST_F(UnitFiles, ForeignHeaderWithMappingAndUnits) {
  const std::string text =
      "# logger v2, exported 2024-05-01\n"
      "Timestamp_ms;AccX_g;AccY_g;AccZ_g;GyrX_dps;GyrY_dps;GyrZ_dps;Status\n"
      "1000;0;0;1;0;0;90;ok\n"
      "// a comment in the middle\n"
      "\n"
      "1010.5;0.5;-0.25;1;180;-45;0;ok\n"
      "1019;0;0;-1;0;0;-90;lost\n";
  UnitReadOptions o;
  o.columns = parse_column_map(
      "time=Timestamp_ms, ax=AccX_g, ay=ACCY_G, az=AccZ_g, gx=GyrX_dps, gy=GyrY_dps, gz=GyrZ_dps");
  o.accel = AccelUnit::kG;
  o.rate = RateUnit::kDegPerS;
  o.time_scale = 1e-3;
  const UnitRecording u = read_unit_csv(write("foreign.csv", text), BodyUnit::kRightFoot, o);
  ASSERT_EQ(u.size(), 3u);
  EXPECT_DOUBLE_EQ(u.time[0], 1.0);
  EXPECT_DOUBLE_EQ(u.time[1], 1.0105);
  EXPECT_DOUBLE_EQ(u.time[2], 1.019);
  EXPECT_DOUBLE_EQ(u.accel(0, 2), kG);
  EXPECT_DOUBLE_EQ(u.accel(1, 0), 0.5 * kG);
  EXPECT_DOUBLE_EQ(u.accel(1, 1), -0.25 * kG);
  EXPECT_DOUBLE_EQ(u.gyro(0, 2), std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(u.gyro(1, 0), std::numbers::pi);
  EXPECT_DOUBLE_EQ(u.gyro(1, 1), -std::numbers::pi / 4);
  EXPECT_FALSE(u.has_mag());
  EXPECT_FALSE(u.has_orientation());
}

TEST_F(UnitFiles, DefaultNamesMatchAliasesCaseAndQuotesWithTabsAndCrLf) {
  const std::string text =
      "\xEF\xBB\xBF\"Time\"\tAcc_X\tACC_Y\tacc_z\tgyr_x\tgyr_y\tgyr_z\tMag_X\tMag_Y\tMag_Z\r\n"
      "0\t1\t2\t3\t4\t5\t6\t7\t8\t9\r\n"
      "0.01\t1\t2\t3\t4\t5\t6\t7\t8\t9\r\n";
  const UnitRecording u = read_unit_csv(write("aliases.txt", text), BodyUnit::kChest);
  ASSERT_EQ(u.size(), 2u);
  EXPECT_EQ(u.accel.row(1), Eigen::RowVector3d(1, 2, 3));
  EXPECT_EQ(u.gyro.row(1), Eigen::RowVector3d(4, 5, 6));
  EXPECT_EQ(u.mag.row(1), Eigen::RowVector3d(7, 8, 9));
}

TEST_F(UnitFiles, NedIsConvertedToZUp) {
  // A unit at rest, level, facing 30° east of north in NED: f = (0, 0, −g), q' = qz(30°).
  const Eigen::Quaterniond q_ned = from_euler_zyx(0, 0, 30 * kDeg);
  std::string text = "time,ax,ay,az,gx,gy,gz,mx,my,mz,qw,qx,qy,qz\n";
  for (int k = 0; k < 3; ++k)
    text += fmt::format("{},0.1,0.2,{},0.01,0.02,0.5,0.2,0.05,0.4,{},{},{},{}\n", 0.01 * k, -kG, q_ned.w(), q_ned.x(),
                        q_ned.y(), q_ned.z());
  UnitReadOptions o;
  o.frame = Frame::kNedZDown;
  const UnitRecording u = read_unit_csv(write("ned.csv", text), BodyUnit::kChest, o);
  EXPECT_EQ(u.accel.row(0), Eigen::RowVector3d(0.1, -0.2, kG));  // +g on z
  EXPECT_EQ(u.gyro.row(0), Eigen::RowVector3d(0.01, -0.02, -0.5));
  EXPECT_EQ(u.mag.row(0), Eigen::RowVector3d(0.2, -0.05, -0.4));
  EXPECT_NEAR(euler_zyx(u.orientation[0]).yaw, -30 * kDeg, 1e-9);  // east of north = clockwise seen from above

  // A tilted NED unit: its z-up quaternion rotates the converted specific force to +g on z.
  const Eigen::Quaterniond tilted = from_euler_zyx(15 * kDeg, -25 * kDeg, 100 * kDeg);
  const Eigen::Vector3d f_ned = rotate(tilted.conjugate(), Eigen::Vector3d(0, 0, -kG));
  std::string t2 = "time,ax,ay,az,gx,gy,gz,roll,pitch,yaw\n";
  for (int k = 0; k < 2; ++k)
    t2 += fmt::format("{},{:.17g},{:.17g},{:.17g},0,0,0,15,-25,100\n", k, f_ned.x(), f_ned.y(), f_ned.z());
  o.angle = AngleUnit::kDeg;
  const UnitRecording v = read_unit_csv(write("ned_euler.csv", t2), BodyUnit::kChest, o);
  const Eigen::Vector3d up = rotate(v.orientation[1], v.accel.row(1).transpose());
  EXPECT_LT((up - Eigen::Vector3d(0, 0, kG)).norm(), 1e-12);
  const EulerZYX e = euler_zyx(v.orientation[1]);
  EXPECT_NEAR(e.roll, 15 * kDeg, 1e-12);
  EXPECT_NEAR(e.pitch, 25 * kDeg, 1e-12);
  EXPECT_NEAR(e.yaw, -100 * kDeg, 1e-12);
}

TEST_F(UnitFiles, EulerColumnsBecomeQuaternionsAndQuaternionsWin) {
  const std::string text = "time,ax,ay,az,gx,gy,gz,roll,pitch,yaw\n0,0,0,9.8,0,0,0,0.1,-0.2,3\n1,0,0,9.8,0,0,0,-3,1.2,-2\n";
  const UnitRecording u = read_unit_csv(write("euler.csv", text), BodyUnit::kChest);
  ASSERT_TRUE(u.has_orientation());
  EXPECT_LT(u.orientation[0].angularDistance(from_euler_zyx(0.1, -0.2, 3)), 1e-15);
  EXPECT_LT(u.orientation[1].angularDistance(from_euler_zyx(-3, 1.2, -2)), 1e-15);
  UnitReadOptions deg;
  deg.angle = AngleUnit::kDeg;
  const UnitRecording d = read_unit_csv(write("euler.csv", text), BodyUnit::kChest, deg);
  EXPECT_LT(d.orientation[0].angularDistance(from_euler_zyx(0.1 * kDeg, -0.2 * kDeg, 3 * kDeg)), 1e-15);

  const std::string both = "time,ax,ay,az,gx,gy,gz,qw,qx,qy,qz,roll,pitch,yaw\n0,0,0,9.8,0,0,0,1,0,0,0,1,1,1\n"
                           "1,0,0,9.8,0,0,0,1.0004,0,0,0,1,1,1\n";
  const UnitRecording b = read_unit_csv(write("both.csv", both), BodyUnit::kChest);
  EXPECT_EQ(b.orientation[1].coeffs(), Eigen::Quaterniond::Identity().coeffs());  // normalised, Euler ignored
}

// ---- Xsens MT Manager exports ----------------------------------------------------------

constexpr const char* kXsensPreamble =
    "// General information:\r\n"
    "//  MT Manager version: 4.6.0\r\n"
    "// Device information:\r\n"
    "//  DeviceId: 00300523\r\n"
    "// Device settings:\r\n"
    "//  Sample rate: 100\r\n"
    "//  Filter Profile: human (46.1)\r\n";

/// 19 rows, SampleTimeFine wrapping after row 7, packets 5, 6, 7 lost (a 40 ms gap).
std::string xsens_rows(bool euler) {
  std::string rows;
  const Eigen::Quaterniond q = from_euler_zyx(0.1, 0.2, 0.3);
  for (int n = 0; n < 22; ++n) {
    if (n == 5 || n == 6 || n == 7) continue;
    const long long tick = (4294967296LL - 1000 + 100LL * n) % 4294967296LL;
    const std::string ori = euler ? "5.72957795\t11.4591559\t17.1887339"
                                  : fmt::format("{:.6f}\t{:.6f}\t{:.6f}\t{:.6f}", q.w(), q.x(), q.y(), q.z());
    rows += fmt::format("{:05d}\t{}\t\t{}\t0.1\t9.8\t0.01\t-0.02\t{}\t0.5\t0.1\t-0.8\t25.5\t{}\t3\t\r\n",
                        (65530 + n) % 65536, tick, n / 4.0, -n / 8.0, ori);
  }
  return rows;
}

TEST_F(UnitFiles, XsensExportWithSampleTimeFineWrapQuaternionAndGap) {
  const std::string header =
      "PacketCounter\tSampleTimeFine\tUTC_Nano\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\tMag_X\tMag_Y\tMag_Z\tTemp"
      "\tQuat_q0\tQuat_q1\tQuat_q2\tQuat_q3\tStatusWord\r\n";
  std::vector<std::string> warnings;
  UnitReadOptions o;
  o.warning = [&](const std::string& w) { warnings.push_back(w); };
  const fs::path p = write("chest.txt", std::string(kXsensPreamble) + header + xsens_rows(false));
  const UnitRecording u = read_unit_csv(p, BodyUnit::kChest, o);
  ASSERT_EQ(u.size(), 19u);
  EXPECT_DOUBLE_EQ(u.time[0], (4294967296.0 - 1000) / 1e4);  // as given, in s
  for (Eigen::Index k = 1; k < 19; ++k) {
    const int n = k < 5 ? static_cast<int>(k) : static_cast<int>(k) + 3;
    EXPECT_NEAR(u.time[k] - u.time[0], n * 0.01, 1e-9) << k;
    EXPECT_DOUBLE_EQ(u.accel(k, 0), n / 4.0);
    EXPECT_DOUBLE_EQ(u.gyro(k, 2), -n / 8.0);
  }
  EXPECT_EQ(u.mag.row(0), Eigen::RowVector3d(0.5, 0.1, -0.8));
  EXPECT_LT(u.orientation[3].angularDistance(from_euler_zyx(0.1, 0.2, 0.3)), 1e-5);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("1 time gap "), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find(p.string()), std::string::npos) << warnings[0];
}

TEST_F(UnitFiles, XsensPacketCounterWithRateEulerInDegreesAndNedDeclared) {
  const std::string header =
      "PacketCounter\tUTC_Nano\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\tMag_X\tMag_Y\tMag_Z\tTemp"
      "\tRoll\tPitch\tYaw\tStatusWord\r\n";
  std::string rows = xsens_rows(true);
  // Drop the SampleTimeFine column from every row.
  std::string stripped;
  for (std::size_t pos = 0; pos < rows.size();) {
    const std::size_t end = rows.find('\n', pos);
    std::string line = rows.substr(pos, end - pos + 1);
    const std::size_t a = line.find('\t'), b = line.find('\t', a + 1);
    stripped += line.erase(a, b - a);
    pos = end + 1;
  }
  const UnitRecording u = read_unit_csv(write("x.txt", std::string(kXsensPreamble) + header + stripped), BodyUnit::kChest);
  ASSERT_EQ(u.size(), 19u);
  EXPECT_DOUBLE_EQ(u.time[4], 0.04);
  EXPECT_DOUBLE_EQ(u.time[5], 0.08);  // packets 5, 6, 7 lost, across the 65535 → 0 wrap
  EXPECT_LT(u.orientation[0].angularDistance(from_euler_zyx(0.1, 0.2, 0.3)), 1e-8);  // degrees by default

  std::vector<std::string> warnings;
  UnitReadOptions o;
  o.warning = [&](const std::string& w) { warnings.push_back(w); };
  const std::string ned = std::string(kXsensPreamble) + "// Coordinate system: NED\r\n" + header + stripped;
  const UnitRecording n = read_unit_csv(write("ned.txt", ned), BodyUnit::kChest, o);
  EXPECT_DOUBLE_EQ(n.accel(0, 2), -9.8);
  EXPECT_DOUBLE_EQ(n.gyro(0, 1), 0.02);
  EXPECT_NEAR(euler_zyx(n.orientation[0]).yaw, -0.3, 1e-7);
  o.frame = Frame::kEnuZUp;  // the caller overrides the file, with a warning
  const UnitRecording e = read_unit_csv(write("ned.txt", ned), BodyUnit::kChest, o);
  EXPECT_DOUBLE_EQ(e.accel(0, 2), 9.8);
  EXPECT_EQ(warnings.size(), 3u);  // two gap warnings and the conflict
}

TEST_F(UnitFiles, XsensWithoutAnyTimeBaseIsAnError) {
  expect_error("// MT Manager\nAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n1\t2\t3\t4\t5\t6\n", 2, "time");
  // With a rate only, rows are 1/rate apart.
  const UnitRecording u = read_unit_csv(
      write("r.txt", "// Update Rate: 50.0Hz\n// Xsens\nAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n1\t2\t3\t4\t5\t6\n1\t2\t3\t4\t5\t6\n"),
      BodyUnit::kChest);
  EXPECT_DOUBLE_EQ(u.time[1], 0.02);
}

// ---- Time stamps ------------------------------------------------------------------------

TEST_F(UnitFiles, JitterIsKeptAndGapsAreCountedNotFilled) {
  std::string text = "time,ax,ay,az,gx,gy,gz\n";
  std::vector<double> t;
  for (int k = 0; k < 100; ++k) t.push_back(0.01 * k + (k % 2 ? 0.002 : -0.002) + (k >= 50 ? 0.5 : 0) + (k >= 80 ? 0.2 : 0));
  for (double v : t) text += fmt::format("{},0,0,9.8,0,0,0\n", v);
  std::vector<std::string> warnings;
  UnitReadOptions o;
  o.warning = [&](const std::string& w) { warnings.push_back(w); };
  const UnitRecording u = read_unit_csv(write("gaps.csv", text), BodyUnit::kChest, o);
  ASSERT_EQ(u.size(), 100u);
  for (Eigen::Index k = 0; k < 100; ++k) EXPECT_EQ(u.time[k], t[static_cast<std::size_t>(k)]);
  EXPECT_EQ(count_time_gaps(u.time), 2u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("2 time gaps"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("line 52"), std::string::npos) << warnings[0];  // the longest ends on row 50
  EXPECT_EQ(count_time_gaps(Eigen::VectorXd::LinSpaced(10, 0, 1)), 0u);
}

// ---- Malformed input ----------------------------------------------------------------------

constexpr const char* kHeader = "time,ax,ay,az,gx,gy,gz\n";

TEST_F(UnitFiles, TimeMustIncreaseAndIsNeverSorted) {
  expect_error(std::string(kHeader) + "0,0,0,9.8,0,0,0\n0.02,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,0,0\n", 4, "time");
  expect_error(std::string(kHeader) + "0,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,0,0\n", 4, "time");
  expect_error("PacketCounter,SampleTimeFine,Acc_X,Acc_Y,Acc_Z,Gyr_X,Gyr_Y,Gyr_Z\n1,100,0,0,9.8,0,0,0\n2,100,0,0,9.8,0,0,0\n",
               3, "SampleTimeFine");
}

TEST_F(UnitFiles, BadValuesNameLineAndColumn) {
  const std::string qh = "time,ax,ay,az,gx,gy,gz,qw,qx,qy,qz\n";
  expect_error(qh + "0,0,0,9.8,0,0,0,1,0,0,0\n0.01,0,0,9.8,0,0,0,0.9,0,0,0\n", 3, "qw");
  expect_error(std::string(kHeader) + "0,0,0,9.8,0,0,0\n0.01,0,nan,9.8,0,0,0\n", 3, "ay");
  expect_error(std::string(kHeader) + "0,0,0,9.8,0,0,0\n0.01,0,0,9.8,,0,0\n", 3, "gx");
  expect_error(std::string(kHeader) + "0,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,0,inf\n", 3, "gz");
  expect_error(std::string(kHeader) + "0,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,x,0\n", 3, "gy");
  expect_error(std::string(kHeader) + "0,0,0,9.8,0,0,0\n0.01,0,0,9.8,0\n", 3, "gy");  // ragged
  expect_error(std::string(kHeader) + "0,0,0,9.8,0,0,0\n", 2, "");                   // one sample
}

TEST_F(UnitFiles, MissingOrMisnamedColumnsNameTheHeader) {
  expect_error("# nothing here\n\n", 0, "");
  expect_error("", 0, "");
  expect_error("0,0,0,9.8,0,0,0\n", 1, "header");
  expect_error("time,ax,ay,az,gx,gy\n0,0,0,9.8,0,0\n", 1, "gz");
  expect_error("ax,ay,az,gx,gy,gz\n0,0,9.8,0,0,0\n", 1, "time");
  expect_error("time,ax,ay,az,gx,gy,gz,qw,qx,qy\n", 1, "qz");
  expect_error("time,ax,ay,az,gx,gy,gz,mx,my\n", 1, "mz");
  expect_error("time,t,ax,ay,az,gx,gy,gz\n", 1, "t");  // two time columns
  UnitReadOptions o;
  o.columns = parse_column_map("gx=GyroX");
  expect_error("# header below\ntime,ax,ay,az,gx,gy,gz\n", 2, "GyroX", o);
  o.columns = parse_column_map("gx=gy");
  expect_error("time,ax,ay,az,gx,gy,gz\n", 1, "gy", o);  // one column for two fields
}

TEST_F(UnitFiles, ColumnMapSyntax) {
  const ColumnMap m = parse_column_map(" TIME = Zeit , qw=, mx=Magnet X,ax=\"A x\"");
  EXPECT_EQ(m.time, "Zeit");
  EXPECT_EQ(m.qw, "");
  EXPECT_EQ(m.mx, "Magnet X");
  EXPECT_EQ(m.ax, "A x");
  EXPECT_EQ(m.ay, "ay");
  EXPECT_EQ(parse_column_map("").gz, "gz");
  EXPECT_THROW(parse_column_map("speed=V"), core::OptionError);
  EXPECT_THROW(parse_column_map("ax=A,ax=B"), core::OptionError);
  EXPECT_THROW(parse_column_map("ax"), core::OptionError);
  try {
    parse_column_map("time=T,acc=AccX");
    ADD_FAILURE();
  } catch (const core::OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'acc'"), std::string::npos) << e.what();
  }
  // Disabling optional groups reads a file without them even when the header has them.
  UnitReadOptions o;
  o.columns = parse_column_map("mx=,my=,mz=");
  const UnitRecording u = read_unit_csv(
      write("m.csv", "time,ax,ay,az,gx,gy,gz,mx,my,mz\n0,0,0,1,0,0,0,1,2,3\n1,0,0,1,0,0,0,1,2,3\n"), BodyUnit::kChest, o);
  EXPECT_FALSE(u.has_mag());
  o.time_scale = 0;
  EXPECT_THROW(read_unit_csv(dir_ / "m.csv", BodyUnit::kChest, o), core::OptionError);
}

// ---- Directories ----------------------------------------------------------------------------

TEST_F(UnitFiles, RecordingDirectoryReadsTheUnitsPresent) {
  write_unit_csv(dir_ / "chest.csv", random_unit(true, true));
  write("left_foot.txt", std::string(kXsensPreamble) +
                             "PacketCounter\tSampleTimeFine\tUTC_Nano\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\tMag_X"
                             "\tMag_Y\tMag_Z\tTemp\tQuat_q0\tQuat_q1\tQuat_q2\tQuat_q3\tStatusWord\r\n" +
                             xsens_rows(false));
  write("notes.csv", "not a unit\n");
  const Recording r = read_recording_dir(dir_);
  ASSERT_EQ(r.units.size(), 2u);
  EXPECT_EQ(r.units[0].unit, BodyUnit::kLeftFoot);
  EXPECT_EQ(r.units[1].unit, BodyUnit::kChest);
  r.Validate();

  write("chest.txt", "x");
  EXPECT_THROW(read_recording_dir(dir_), core::InputError);
  const fs::path empty = dir_ / "empty";
  fs::create_directories(empty);
  try {
    read_recording_dir(empty);
    ADD_FAILURE();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.file(), empty.string());
    EXPECT_NE(std::string(e.what()).find("no unit files"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_recording_dir(dir_ / "missing"), core::InputError);
}

}  // namespace
}  // namespace isense::pdr
