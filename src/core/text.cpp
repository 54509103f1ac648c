#include "armkin/text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

#include "armkin/error.hpp"

namespace armkin {

std::string format_number(const char* format, double v) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, format, v);
  if (n < 0) return {};
  if (static_cast<size_t>(n) < sizeof buf) return std::string(buf, static_cast<size_t>(n));
  std::string out(static_cast<size_t>(n) + 1, '\0');  // a fixed form of a huge number
  std::snprintf(out.data(), out.size(), format, v);
  out.resize(static_cast<size_t>(n));
  return out;
}

namespace {
// "%.<p><conversion>", with the precision written into the format.
std::string with_precision(double v, int precision, char conversion) {
  char format[16];
  std::snprintf(format, sizeof format, "%%.%d%c", precision, conversion);
  return format_number(format, v);
}
}  // namespace

std::string format_g(double v, int precision) { return with_precision(v, precision, 'g'); }
std::string format_fixed(double v, int digits) { return with_precision(v, digits, 'f'); }
std::string format_sci(double v, int digits) { return with_precision(v, digits, 'e'); }
std::string format_mm(double metres, int digits) { return format_fixed(metres * 1e3, digits) + " mm"; }
std::string format_readable(double v, int digits) {
  const double a = std::fabs(v);
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
  return a == 0 || (a >= 1e-3 && a < 1e6) ? format_fixed(v, digits) : format_sci(v, digits);
}

// %g with at least the digits of the shortest text that reads back as v (std::to_chars): the
// same as %g where six digits are enough (1000, 0.0001, 1e+06), and 1.6900001 stays 1.6900001
// beside a limit of 1.69.
std::string number_text(double v) {
  if (!std::isfinite(v)) return format_g(v);
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  int digits = 0;
  for (const char* c = buf; c != r.ptr && *c != 'e'; ++c) digits += *c >= '0' && *c <= '9';
  return format_g(v, std::max(digits, 6));
}

namespace detail {
void throw_unknown_name(const std::string& what, const std::string& text, const char* plural,
                        const std::string& choices) {
  throw InputError("unknown " + what + " '" + text + "'; " + plural + ": " + choices);
}
}  // namespace detail

}  // namespace armkin
