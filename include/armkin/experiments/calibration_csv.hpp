// The measurements `armkin calibrate --data obs.csv` reads: one row per pose, strictly checked.
//
// The header names every chain joint (any order) and then either x,y,z (a measured tool point, m)
// or x,y,z,qw,qx,qy,qz (a measured tool pose; quaternion (w, x, y, z), unit). Joint angles are in
// rad, or in degrees with CsvOptions::degrees (what LeRobot records). Blank lines and lines that
// start with '#' are skipped. Every problem is an InputError of one line naming the file, the line
// and the column.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/kinematic_fit.hpp"

namespace armkin::experiments {

struct CsvOptions {
  bool degrees = false;             // joint columns in degrees (slide joints stay in m)
  bool allow_out_of_range = false;  // accept angles outside the joint limits, counting them
};

struct CalibrationData {
  PoseObservations obs;     // q in chain order, rad or m; p_WE; R_WE (identity for point rows)
  bool poses = false;       // the quaternion columns are present
  int out_of_range_rows = 0;  // rows with an angle outside its limits (with allow_out_of_range)
  std::vector<int> lines;   // (rows) the file line of each row, for messages
};

// The limits of a data file (docs/bad-input.md): its size, and its rows. A row costs about
// 8 * (dof + 13) bytes once parsed (q, the point, the rotation, the line number).
inline constexpr uintmax_t kMaxCsvBytes = 64u << 20;  // 64 MiB
inline constexpr int kMaxCsvRows = 100'000;  // the fit's Jacobian is 3 (or 6) rows a row

// Parses text (named `name` in messages) for chain. A leading UTF-8 byte-order mark is skipped.
// Refuses, as an encoding problem: UTF-16 or UTF-32 (a byte-order mark, or NULs between the
// characters), any other NUL byte, a second byte-order mark, a CR without LF. Refuses a measured coordinate beyond kMaxMeasuredM (armkin/experiments/calibrate.hpp), a joint
// value beyond 1e6, more than kMaxCsvRows rows.
CalibrationData parse_calibration_csv(const std::string& text, const std::string& name, const Chain& chain,
                                      const CsvOptions& options = {});
// Reads the file at path (armkin/files.hpp's read_regular_file, kMaxCsvBytes), then parse_calibration_csv.
CalibrationData read_calibration_csv(const std::string& path, const Chain& chain, const CsvOptions& options = {});

// How far a quaternion's norm may be from 1 (measured poses print 6 or more digits).
inline constexpr double kUnitQuatTolerance = 1e-4;

}  // namespace armkin::experiments
