// libFuzzer target: the --direction parser (AXIS:DX,DY,DZ). It either returns an axis 0..2 and a
// finite, nonzero direction whose normalisation is a unit vector, or throws InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "armkin/error.hpp"
#include "armkin/spatial.hpp"
#include "parse.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto d = armkin::cli::parse_direction(text);
    if (d.axis < 0 || d.axis > 2) __builtin_trap();
    armkin::Vec3 u;
    if (!armkin::normalized(d.direction_W, u)) __builtin_trap();
    const double n = armkin::norm(u);
    if (!(std::fabs(n - 1) <= 1e-15)) __builtin_trap();
  } catch (const armkin::InputError& e) {
    const std::string msg = e.what();
    if (msg.empty() || msg.find('\n') != std::string::npos) __builtin_trap();
  }
  return 0;
}
