// The calibration CSV reader: what it accepts, and a one-line error for everything else.
#include "armkin/experiments/calibration_csv.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "armkin/error.hpp"
#include "armkin/mujoco/model.hpp"
#include "mujoco_fixture.hpp"

namespace armkin::experiments {
namespace {

const Chain& so101() {
  static const Chain chain = mj::load_arm(test::embedded_so101(), ChainSpec{}).chain;
  return chain;
}

const std::string kJoints = "shoulder_pan,shoulder_lift,elbow_flex,wrist_flex,wrist_roll";

// The error message for text, or "" when it parses.
std::string error_of(const std::string& text, const CsvOptions& options = {}) {
  try {
    parse_calibration_csv(text, "obs.csv", so101(), options);
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    return m;
  }
  return "";
}

TEST(CalibrationCsv, ReadsPointsInAnyColumnOrder) {
  const std::string text = "# a comment\n\nx,y,z," + kJoints + "\n0.1, 0.2 ,0.3,0,0.1,-0.2,0.3,1.0\r\n0.4,0.5,0.6,0.01,0,0,0,0\n";
  const CalibrationData d = parse_calibration_csv(text, "obs.csv", so101());
  ASSERT_EQ(d.obs.size(), 2);
  EXPECT_FALSE(d.poses);
  EXPECT_EQ(d.obs.dof, 5);
  EXPECT_EQ(d.obs.q[1], 0.1);
  EXPECT_EQ(d.obs.q[4], 1.0);
  EXPECT_EQ(d.obs.q[5], 0.01);
  EXPECT_EQ(d.obs.p_WE[1][2], 0.6);
  EXPECT_EQ(d.lines[0], 4);
  EXPECT_EQ(d.out_of_range_rows, 0);
}

TEST(CalibrationCsv, ReadsPosesAndDegrees) {
  const double h = std::sqrt(0.5);
  const std::string text = kJoints + ",x,y,z,qw,qx,qy,qz\n90,0,0,0,-45,0.1,0.2,0.3," + std::to_string(h) + ",0," + std::to_string(h) + ",0\n";
  const CalibrationData d = parse_calibration_csv(text, "obs.csv", so101(), {true, false});
  ASSERT_TRUE(d.poses);
  EXPECT_NEAR(d.obs.q[0], std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(d.obs.q[4], -std::numbers::pi / 4, 1e-15);
  // 90 degrees about y: x goes to -z.
  EXPECT_NEAR(d.obs.R_WE[0][6], -1, 1e-6);
  EXPECT_NEAR(d.obs.R_WE[0][2], 1, 1e-6);
}

TEST(CalibrationCsv, MissingOrForeignColumns) {
  EXPECT_NE(error_of("shoulder_pan,shoulder_lift,elbow_flex,wrist_flex,x,y,z\n0,0,0,0,0,0,0\n")
                .find("obs.csv: missing column 'wrist_roll'"),
            std::string::npos);
  EXPECT_NE(error_of(kJoints + ",x,y\n0,0,0,0,0,0,0\n").find("missing column 'z'"), std::string::npos);
  EXPECT_NE(error_of(kJoints + ",x,y,z,qw\n0,0,0,0,0,0,0,0,1\n").find("missing column 'qx'"), std::string::npos);
  // The gripper is a joint of the model, but not of the chain to gripperframe.
  const std::string m = error_of(kJoints + ",gripper,x,y,z\n0,0,0,0,0,0,0,0,0\n");
  EXPECT_NE(m.find("column 'gripper' is not a joint of the chain to 'gripperframe' (joints: shoulder_pan"), std::string::npos) << m;
  EXPECT_NE(error_of(kJoints + ",x,x,y,z\n0,0,0,0,0,0,0,0,0\n").find("column 'x' appears twice"), std::string::npos);
  EXPECT_NE(error_of("").find("no header line"), std::string::npos);
  EXPECT_NE(error_of(kJoints + ",x,y,z\n").find("no data rows"), std::string::npos);
}

TEST(CalibrationCsv, CellsMustBeFiniteNumbers) {
  const std::string h = kJoints + ",x,y,z\n";
  EXPECT_NE(error_of(h + "0,0,abc,0,0,0,0,0\n").find("obs.csv line 2, column 'elbow_flex': 'abc' is not a number"), std::string::npos);
  EXPECT_NE(error_of(h + "0,0,0,0,0,nan,0,0\n").find("column 'x': 'nan' is not a finite number"), std::string::npos);
  EXPECT_NE(error_of(h + "0,0,0,0,0,0,inf,0\n").find("column 'y': 'inf' is not a finite number"), std::string::npos);
  EXPECT_NE(error_of(h + "0,0,0,0,0,0,0,1e999\n").find("'1e999' is not a finite number"), std::string::npos);
  EXPECT_NE(error_of(h + "0,0,0,0,0,0,0,\n").find("column 'z': '' is not a number"), std::string::npos);
  EXPECT_NE(error_of(h + "0,0,0,0,0,0,0\n").find("line 2: 7 cells, the header has 8"), std::string::npos);
}

TEST(CalibrationCsv, AnglesOutsideTheLimits) {
  const std::string text = kJoints + ",x,y,z\n0,0,0,0,0,0,0,0\n0,0,1.8,0,0,0,0,0\n";
  const std::string m = error_of(text);
  // The library names the parameter; the CLI puts its flag, --allow-out-of-range, in its place.
  EXPECT_NE(m.find("obs.csv line 3, column 'elbow_flex': 1.8 is outside the joint's range [-1.69, 1.69] rad (give allow_out_of_range"),
            std::string::npos)
      << m;
  const CalibrationData d = parse_calibration_csv(text, "obs.csv", so101(), {false, true});
  EXPECT_EQ(d.out_of_range_rows, 1);
  EXPECT_EQ(d.obs.q[7], 1.8);
  EXPECT_NE(error_of(kJoints + ",x,y,z\n0,0,100,0,0,0,0,0\n", {true, false}).find("100 deg is outside the joint's range [-96.8"),
            std::string::npos);
}

TEST(CalibrationCsv, QuaternionsMustBeUnit) {
  const std::string m = error_of(kJoints + ",x,y,z,qw,qx,qy,qz\n0,0,0,0,0,0,0,0,1,0.1,0,0\n");
  EXPECT_NE(m.find("obs.csv line 2: the quaternion (qw, qx, qy, qz) has norm 1.004987562112089, not 1"), std::string::npos) << m;
  EXPECT_NE(error_of(kJoints + ",x,y,z,qw,qx,qy,qz\n0,0,0,0,0,0,0,0,0,0,0,0\n").find("has norm 0, not 1"), std::string::npos);
  EXPECT_EQ(error_of(kJoints + ",x,y,z,qw,qx,qy,qz\n0,0,0,0,0,0,0,0,1.00001,0,0,0\n"), "");  // printed to 6 digits
}

TEST(CalibrationCsv, FileErrors) {
  EXPECT_THROW(read_calibration_csv("/no/such/obs.csv", so101()), InputError);
  const std::string path = test::write_temp_xml(kJoints + ",x,y,z\n0,0,0,0,0,0.1,0.2,0.3\n", "obs");
  EXPECT_EQ(read_calibration_csv(path, so101()).obs.size(), 1);
}

}  // namespace

// Issue 27: a byte-order mark is read past; huge values, too many rows and files that are not
// regular files are refused with one line.
TEST(CalibrationCsv, ByteOrderMarkIsRead) {
  const std::string body = kJoints + ",x,y,z\n0,0.1,-0.2,0.3,1.0,0.1,0.2,0.3\n";
  const CalibrationData plain = parse_calibration_csv(body, "obs.csv", so101());
  const CalibrationData bom = parse_calibration_csv("\xEF\xBB\xBF" + body, "obs.csv", so101());
  EXPECT_EQ(bom.obs.q, plain.obs.q);
  EXPECT_EQ(bom.obs.p_WE, plain.obs.p_WE);
  // With the header after a comment, and with x first: the mark is only ever at the start.
  EXPECT_EQ(error_of("\xEF\xBB\xBFx,y,z," + kJoints + "\n0.1,0.2,0.3,0,0,0,0,0\n"), "");
  EXPECT_EQ(error_of("\xEF\xBB\xBF# c\n" + body), "");
}

TEST(CalibrationCsv, HugeValuesAreRefused) {
  for (const std::string v : {"1e308", "-1e308", "1001", "1e4"}) {
    SCOPED_TRACE(v);
    const std::string m = error_of(kJoints + ",x,y,z\n0,0,0,0,0,0.1,0.2," + v + "\n");
    EXPECT_NE(m.find("obs.csv line 2, column 'z': "), std::string::npos) << m;
    EXPECT_NE(m.find("m is beyond 1000 m from the origin"), std::string::npos) << m;
    EXPECT_LT(m.size(), 200u) << m;  // echoed compactly
  }
  EXPECT_EQ(error_of(kJoints + ",x,y,z\n0,0,0,0,0,0.1,0.2,999\n"), "");
  const std::string q = error_of(kJoints + ",x,y,z\n1e300,0,0,0,0,0.1,0.2,0.3\n", {false, true});
  EXPECT_NE(q.find("column 'shoulder_pan': 1e+300 is too large for a joint reading"), std::string::npos) << q;
}

TEST(CalibrationCsv, RowLimit) {
  std::string text = kJoints + ",x,y,z\n";
  const std::string row = "0,0,0,0,0,0.1,0.2,0.3\n";
  text.reserve(text.size() + row.size() * (kMaxCsvRows + 1));
  for (int i = 0; i <= kMaxCsvRows; ++i) text += row;
  const std::string m = error_of(text);
  EXPECT_NE(m.find("more than " + std::to_string(kMaxCsvRows) + " data rows"), std::string::npos) << m;
}

// An encoding problem is named as one, in the text itself (every face parses text here).
TEST(CalibrationCsv, EncodingProblemsAreNamed) {
  const std::string rows = kJoints + ",x,y,z\n0,0,0,0,0,0.1,0.2,0.3\n";
  std::string wide;
  for (char c : rows) wide += std::string{c, '\0'};
  EXPECT_EQ(error_of("\xFF\xFE" + wide), "obs.csv: an encoding problem: the file is UTF-16 (it starts with a byte-order mark); save it as UTF-8");
  EXPECT_NE(error_of(wide).find("obs.csv: an encoding problem: NUL bytes between the characters"), std::string::npos);
  EXPECT_EQ(error_of(rows + std::string(1, '\0')), "obs.csv line 3: an encoding problem: a NUL byte (byte " +
                                                        std::to_string(rows.size() + 1) + "); a CSV file is text");
  EXPECT_NE(error_of("\xEF\xBB\xBF\xEF\xBB\xBF" + rows).find("obs.csv line 1: an encoding problem: a second UTF-8 byte-order mark"),
            std::string::npos);
  std::string mac = rows;
  for (char& c : mac) c = c == '\n' ? '\r' : c;
  EXPECT_NE(error_of(mac).find("obs.csv line 1: an encoding problem: the lines end in CR alone"), std::string::npos);
  EXPECT_NE(error_of(kJoints + ",x,y,z\r0,0,0,0,0,0.1,0.2,0.3\n").find("a CR without LF"), std::string::npos);
  // What is fine: one leading mark, CRLF line ends, a last line without an end.
  EXPECT_EQ(error_of("\xEF\xBB\xBF" + kJoints + ",x,y,z\r\n0,0,0,0,0,0.1,0.2,0.3"), "");
}

TEST(CalibrationCsv, OnlyRegularFilesAreRead) {
  const auto error_reading = [](const std::string& path) {
    try {
      read_calibration_csv(path, so101());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_reading("/dev/zero").find("is not a regular file"), std::string::npos);
  EXPECT_NE(error_reading("/dev/null").find("is not a regular file"), std::string::npos);
  EXPECT_NE(error_reading("/tmp").find("'/tmp' is not a regular file: it is a directory"), std::string::npos);
  EXPECT_NE(error_reading("").find("the path is empty"), std::string::npos);
  EXPECT_NE(error_reading("/no/such.csv").find("'/no/such.csv' not found"), std::string::npos);
  const std::string fifo = testing::TempDir() + "armkin_csv_fifo";
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(error_reading(fifo).find("is not a regular file: it is a FIFO"), std::string::npos);  // no hang
  std::remove(fifo.c_str());
}

}  // namespace armkin::experiments
