// libFuzzer target: the calibration CSV reader (calibrate --data) on the SO-101's chain. The first
// byte chooses the options (bit 0 --degrees, bit 1 --allow-out-of-range), the rest is the file's
// text. A failure is a crash, a hang, an error of more than one line, or accepted rows with a
// value the reader promises to refuse: a non-finite number, a measured coordinate beyond
// kMaxMeasuredM, an angle outside the limits (without allow_out_of_range), a rotation that is not
// one, more than kMaxCsvRows rows, or an encoding problem (a NUL, a second byte-order mark, a CR
// without LF).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "armkin/chain.hpp"
#include "armkin/error.hpp"
#include "armkin/experiments/calibrate.hpp"
#include "armkin/experiments/calibration_csv.hpp"
#include "armkin/mujoco/messages.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"

namespace {

void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "csv_fuzz: %s\n", what);
    __builtin_trap();
  }
}

const armkin::Chain& so101() {
  static const armkin::Chain chain = [] {
    armkin::mj::MessageSink sink;
    return armkin::mj::load_arm("", armkin::ChainSpec{}).chain;  // the embedded SO-101
  }();
  return chain;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const armkin::Chain& chain = so101();
  armkin::experiments::CsvOptions options;
  options.degrees = (data[0] & 1) != 0;
  options.allow_out_of_range = (data[0] & 2) != 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  armkin::experiments::CalibrationData d;
  try {
    d = armkin::experiments::parse_calibration_csv(text, "fuzz.csv", chain, options);
  } catch (const armkin::InputError& e) {
    require(std::string(e.what()).find('\n') == std::string::npos, "an error message of more than one line");
    return 0;
  }
  // Accepted text is UTF-8 or ASCII lines: no NUL, no second byte-order mark, no CR without LF.
  require(text.find('\0') == std::string::npos, "a NUL byte was accepted");
  require(text.find("\xEF\xBB\xBF", text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0) == std::string::npos,
          "a second byte-order mark was accepted");
  for (size_t cr = text.find('\r'); cr != std::string::npos; cr = text.find('\r', cr + 1))
    require(cr + 1 < text.size() && text[cr + 1] == '\n', "a CR without LF was accepted");
  const int n = chain.dof();
  require(d.obs.size() >= 1 && d.obs.size() <= armkin::experiments::kMaxCsvRows, "a row count outside 1..kMaxCsvRows");
  require(static_cast<int>(d.obs.q.size()) == d.obs.size() * n && d.obs.R_WE.size() == d.obs.p_WE.size() &&
              d.lines.size() == d.obs.p_WE.size(),
          "arrays of different lengths");
  int outside = 0;
  for (int k = 0; k < d.obs.size(); ++k) {
    bool out = false;
    for (int c = 0; c < n; ++c) {
      const double q = d.obs.q[static_cast<size_t>(k) * n + c];
      require(std::isfinite(q), "a joint reading is not finite");
      const armkin::Range r = armkin::limit_range(chain, c);
      out |= q < r.lower || q > r.upper;
    }
    require(!out || options.allow_out_of_range, "an angle outside the limits was accepted");
    outside += out;
    for (double v : d.obs.p_WE[k])
      require(std::isfinite(v) && std::fabs(v) <= armkin::experiments::kMaxMeasuredM, "a measured coordinate out of bounds");
    const armkin::Mat3& R = d.obs.R_WE[k];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double dot = R[i] * R[j] + R[3 + i] * R[3 + j] + R[6 + i] * R[6 + j];
        require(std::isfinite(dot) && std::fabs(dot - (i == j ? 1 : 0)) < 1e-9, "a measured rotation is not a rotation");
      }
  }
  require(outside == d.out_of_range_rows, "the out-of-range count is wrong");
  return 0;
}
