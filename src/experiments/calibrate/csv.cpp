#include "armkin/experiments/calibration_csv.hpp"
#include "armkin/experiments/params.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "armkin/error.hpp"
#include "armkin/experiments/calibrate.hpp"
#include "armkin/files.hpp"
#include "armkin/random.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// The line (from 1) of byte `at`.
int line_of(const std::string& text, size_t at) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// What makes the text something other than UTF-8 or ASCII lines, before any cell is read: each
// would otherwise surface as a strange column name or "is not a number".
void check_encoding(const std::string& text, const std::string& name) {
  auto refuse = [&](const std::string& where, const std::string& what) {
    throw InputError(where + ": an encoding problem: " + what);
  };
  const std::string_view bom = "\xEF\xBB\xBF";
  if (text.compare(0, 4, std::string("\0\0\xFE\xFF", 4)) == 0 || text.compare(0, 4, std::string("\xFF\xFE\0\0", 4)) == 0)
    refuse(name, "the file is UTF-32 (it starts with a byte-order mark); save it as UTF-8");
  if (text.compare(0, 2, "\xFF\xFE") == 0 || text.compare(0, 2, "\xFE\xFF") == 0)
    refuse(name, "the file is UTF-16 (it starts with a byte-order mark); save it as UTF-8");
  if (const size_t nul = text.find('\0'); nul != std::string::npos) {
    // UTF-16 without its mark: a NUL beside every ASCII character.
    const size_t probe = std::min<size_t>(text.size(), 64);
    const auto nuls = std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(probe), '\0');
    if (probe >= 4 && 2 * nuls + 2 >= static_cast<std::ptrdiff_t>(probe))
      refuse(name, "NUL bytes between the characters: the file looks like UTF-16 without a byte-order mark; save it as UTF-8");
    refuse(name + " line " + std::to_string(line_of(text, nul)), "a NUL byte (byte " + std::to_string(nul + 1) + "); a CSV file is text");
  }
  const size_t start = text.compare(0, 3, bom) == 0 ? 3 : 0;
  if (const size_t again = text.find(bom, start); again != std::string::npos)
    refuse(name + " line " + std::to_string(line_of(text, again)),
           "a second UTF-8 byte-order mark (as when two files are joined); remove it");
  for (size_t cr = text.find('\r'); cr != std::string::npos; cr = text.find('\r', cr + 1))
    if (cr + 1 == text.size() || text[cr + 1] != '\n')
      refuse(name + " line " + std::to_string(line_of(text, cr)),
             text.find('\n') == std::string::npos
                 ? "the lines end in CR alone (old Mac line ends); save the file with LF or CRLF line ends"
                 : "a CR without LF among the line ends; save the file with LF or CRLF line ends");
}

}  // namespace

CalibrationData parse_calibration_csv(const std::string& text, const std::string& name, const Chain& chain,
                                      const CsvOptions& options) {
  const int n = chain.dof();
  const std::vector<std::string> joints = chain.coord_names();
  const std::vector<std::string> point_cols{"x", "y", "z"};
  const std::vector<std::string> quat_cols{"qw", "qx", "qy", "qz"};
  const std::string expected = "the header names the chain's joints (" + join_names(joints) +
                               ") and x,y,z, or x,y,z,qw,qx,qy,qz";
  check_encoding(text, name);
  // A UTF-8 byte-order mark (spreadsheets write one) is not part of the first column's name.
  std::istringstream in(text);
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) in.ignore(3);
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  int header_line = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    header = split(t);
    header_line = line_no;
    break;
  }
  if (header.empty()) throw InputError(name + ": no header line; " + expected);
  // Column roles: -1 - c for joint c, else 0..6 for x y z qw qx qy qz.
  std::vector<int> role(header.size());
  std::vector<int> joint_col(n, -1), value_col(7, -1);
  for (size_t i = 0; i < header.size(); ++i) {
    const std::string& h = header[i];
    if (h.empty()) throw InputError(name + " line " + std::to_string(header_line) + ": column " + std::to_string(i + 1) + " has no name; " + expected);
    const auto j = std::find(joints.begin(), joints.end(), h);
    const auto pc = std::find(point_cols.begin(), point_cols.end(), h);
    const auto qc = std::find(quat_cols.begin(), quat_cols.end(), h);
    int r = 0;
    if (j != joints.end()) {
      r = -1 - static_cast<int>(j - joints.begin());
      if (joint_col[j - joints.begin()] >= 0) throw InputError(name + ": column '" + h + "' appears twice");
      joint_col[j - joints.begin()] = static_cast<int>(i);
    } else if (pc != point_cols.end() || qc != quat_cols.end()) {
      r = pc != point_cols.end() ? static_cast<int>(pc - point_cols.begin()) : 3 + static_cast<int>(qc - quat_cols.begin());
      if (value_col[r] >= 0) throw InputError(name + ": column '" + h + "' appears twice");
      value_col[r] = static_cast<int>(i);
    } else {
      throw InputError(name + ": column '" + h + "' is not a joint of the chain to '" + chain.end().name + "' (joints: " +
                       join_names(joints) + ") nor one of x, y, z, qw, qx, qy, qz");
    }
    role[i] = r;
  }
  for (int c = 0; c < n; ++c)
    if (joint_col[c] < 0) throw InputError(name + ": missing column '" + joints[c] + "'; " + expected);
  for (int k = 0; k < 3; ++k)
    if (value_col[k] < 0) throw InputError(name + ": missing column '" + point_cols[k] + "'; " + expected);
  const int quats = static_cast<int>(std::count_if(value_col.begin() + 3, value_col.end(), [](int c) { return c >= 0; }));
  if (quats != 0 && quats != 4)
    for (int k = 0; k < 4; ++k)
      if (value_col[3 + k] < 0)
        throw InputError(name + ": missing column '" + quat_cols[k] + "' (a pose row needs qw, qx, qy, qz); " + expected);

  CalibrationData data;
  data.poses = quats == 4;
  data.obs.dof = n;
  const double to_rad = options.degrees ? std::numbers::pi / 180 : 1.0;
  std::vector<double> cells(header.size());
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> items = split(t);
    const std::string where = name + " line " + std::to_string(line_no);
    if (items.size() != header.size())
      throw InputError(where + ": " + std::to_string(items.size()) + " cells, the header has " + std::to_string(header.size()));
    for (size_t i = 0; i < items.size(); ++i) {
      const std::string& item = items[i];
      char* end = nullptr;
      errno = 0;
      const double v = item.empty() ? 0 : std::strtod(item.c_str(), &end);
      if (item.empty() || end != item.c_str() + item.size())
        throw InputError(where + ", column '" + header[i] + "': '" + item + "' is not a number");
      if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1))
        throw InputError(where + ", column '" + header[i] + "': '" + item + "' is not a finite number");
      // Measured coordinates within kMaxMeasuredM, joint values within 1e6 (rad, deg or m: the
      // limits check them again unless --allow-out-of-range): beyond, the fit's sums overflow.
      const bool coordinate = role[i] >= 0 && role[i] < 3;
      if (coordinate && std::abs(v) > kMaxMeasuredM)
        throw InputError(where + ", column '" + header[i] + "': " + number_text(v) + " m is beyond " + number_text(kMaxMeasuredM) +
                         " m from the origin; a measured tool point is in metres");
      if (role[i] < 0 && std::abs(v) > 1e6)
        throw InputError(where + ", column '" + header[i] + "': " + number_text(v) + " is too large for a joint reading");
      cells[i] = v;
    }
    bool outside = false;
    for (int c = 0; c < n; ++c) {
      const ChainJoint& jt = chain.joints()[chain.coord_joint()[c]];
      const double q = cells[joint_col[c]] * (jt.type == JointType::kHinge ? to_rad : 1.0);
      const Range lim = limit_range(chain, c);
      if (q < lim.lower || q > lim.upper) {
        if (!options.allow_out_of_range)
          throw ParamError(where + ", column '" + joints[c] + "': " + number_text(cells[joint_col[c]]) + (options.degrees && jt.type == JointType::kHinge ? " deg" : "") +
                           " is outside the joint's range [" + number_text(lim.lower / (jt.type == JointType::kHinge ? to_rad : 1.0)) + ", " +
                           number_text(lim.upper / (jt.type == JointType::kHinge ? to_rad : 1.0)) + "]" +
                           (options.degrees ? "" : " rad") + " (give {allow_out_of_range} to keep such rows)"_marks);
        outside = true;
      }
      data.obs.q.push_back(q);
    }
    data.out_of_range_rows += outside;
    data.obs.p_WE.push_back({cells[value_col[0]], cells[value_col[1]], cells[value_col[2]]});
    Mat3 R{1, 0, 0, 0, 1, 0, 0, 0, 1};
    if (data.poses) {
      Quat q{cells[value_col[3]], cells[value_col[4]], cells[value_col[5]], cells[value_col[6]]};
      const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (!(std::abs(len - 1) <= kUnitQuatTolerance))
        throw InputError(where + ": the quaternion (qw, qx, qy, qz) has norm " + number_text(len) + ", not 1 (within " +
                         number_text(kUnitQuatTolerance) + ")");
      for (double& x : q) x /= len;
      R = quat_to_matrix(q);
    }
    data.obs.R_WE.push_back(R);
    data.lines.push_back(line_no);
    if (data.obs.size() > kMaxCsvRows)
      throw InputError(name + ": more than " + std::to_string(kMaxCsvRows) + " data rows (line " + std::to_string(line_no) +
                       "); a calibration needs hundreds");
  }
  if (data.obs.size() == 0) throw InputError(name + ": no data rows after the header");
  return data;
}

CalibrationData read_calibration_csv(const std::string& path, const Chain& chain, const CsvOptions& options) {
  return parse_calibration_csv(read_regular_file(path, "data file", kMaxCsvBytes), path, chain, options);
}

}  // namespace armkin::experiments
