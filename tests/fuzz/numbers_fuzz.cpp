// libFuzzer target: the numeric-list parser behind --target, --from, --eps, --kp-list and --swap.
// It either returns finite numbers (as many as asked for) or throws InputError with one line;
// anything else (a crash, another exception, a non-finite value, a line break) is a failure.
#include <cstddef>
#include <cstdint>
#include <cmath>
#include <string>

#include "armkin/error.hpp"
#include "parse.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (size_t expected : {size_t{0}, size_t{3}}) {
    try {
      const auto v = armkin::cli::parse_numbers(text, "--target", expected);
      if (v.empty() || (expected && v.size() != expected)) __builtin_trap();
      for (double x : v)
        if (!std::isfinite(x)) __builtin_trap();
    } catch (const armkin::InputError& e) {
      const std::string msg = e.what();
      if (msg.empty() || msg.find('\n') != std::string::npos) __builtin_trap();
    }
  }
  try {
    armkin::cli::parse_seed(text);
  } catch (const armkin::InputError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) __builtin_trap();
  }
  return 0;
}
