#include "parse.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "armkin/error.hpp"
#include "armkin/spatial.hpp"
#include "armkin/text.hpp"

namespace armkin::cli {

namespace {
// An entry quoted back in an error: at most 40 characters, control characters shown as '?', so
// that the message stays one readable line whatever was typed.
std::string quoted(const std::string& s) {
  std::string out;
  for (char c : s.substr(0, 40)) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
  if (s.size() > 40) out += "...";
  return "'" + out + "'";
}
}  // namespace

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size() && !text.empty()) {
    const size_t comma = text.find(',', start);
    const size_t end = comma == std::string::npos ? text.size() : comma;
    std::string item = text.substr(start, end - start);
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    out.push_back(first == std::string::npos ? "" : item.substr(first, last - first + 1));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::vector<double> parse_numbers(const std::string& text, const std::string& flag, size_t expected) {
  const std::vector<std::string> items = split_names(text);
  if (items.empty()) throw InputError(flag + " needs at least one number, got an empty list");
  if (items.size() > kMaxListEntries)
    throw InputError(flag + " takes at most " + std::to_string(kMaxListEntries) + " numbers, got " +
                     std::to_string(items.size()));
  std::vector<double> out;
  for (const auto& item : items) {
    if (item.empty()) throw InputError(flag + ": '' is not a number (an empty entry in " + quoted(text) + ")");
    // strtod also reads hex floats, "nan(...)" and "infinity"; the checks below refuse the last
    // two, and a hex float is a number.
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(item.c_str(), &end);
    if (end != item.c_str() + item.size() || item.find('\0') != std::string::npos)
      throw InputError(flag + ": " + quoted(item) + " is not a number");
    if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1))
      throw InputError(flag + ": " + quoted(item) + " is not a finite number");
    out.push_back(v);
  }
  if (expected > 0 && out.size() != expected)
    throw InputError(flag + " needs " + std::to_string(expected) + " numbers, got " + std::to_string(out.size()));
  return out;
}

experiments::IkDirection parse_direction(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw InputError("--direction takes AXIS:DX,DY,DZ (axis x, y or z), got " + quoted(text));
  const std::string axis = text.substr(0, colon);
  experiments::IkDirection d;
  d.axis = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
  if (d.axis < 0) throw InputError("unknown axis " + quoted(axis) + " in --direction; axes: x, y, z");
  const auto v = parse_numbers(text.substr(colon + 1), "--direction", 3);
  d.direction_W = {v[0], v[1], v[2]};
  Vec3 unit;
  if (!normalized(d.direction_W, unit)) throw InputError("--direction must not be the zero vector");
  return d;
}

ImageSize parse_size(const std::string& text, const std::string& flag) {
  const auto x = text.find('x');
  auto whole = [](const std::string& t) {
    return !t.empty() && t.size() <= 6 && t.find_first_not_of("0123456789") == std::string::npos;
  };
  if (x == std::string::npos || !whole(text.substr(0, x)) || !whole(text.substr(x + 1)))
    throw InputError(flag + " takes WxH in whole pixels (e.g. 800x600), got " + quoted(text));
  const ImageSize s{std::stoi(text.substr(0, x)), std::stoi(text.substr(x + 1))};
  for (const int v : {s.width, s.height})
    if (v < mj::kMinImageSide || v > mj::kMaxImageSide)
      throw InputError(flag + ": each side must be from " + std::to_string(mj::kMinImageSide) + " to " +
                       std::to_string(mj::kMaxImageSide) + " pixels, got " + quoted(text));
  return s;
}

mj::Camera parse_camera(const std::string& text, const std::string& flag) {
  const auto v = parse_numbers(text, flag, 6);
  mj::Camera c{v[0], v[1], v[2], {v[3], v[4], v[5]}};
  if (c.elevation_deg < -90 || c.elevation_deg > 90)
    throw InputError(flag + ": the elevation (the second number) must be from -90 to 90 degrees, got " +
                     quoted(split_names(text)[1]));
  if (!(c.distance_m > 0))
    throw InputError(flag + ": the distance (the third number) must be > 0 m, got " + quoted(split_names(text)[2]));
  return c;
}

std::vector<double> parse_pose(const std::string& text, const std::string& flag) {
  const std::vector<std::string> items = split_names(text);
  if (items.empty()) throw InputError(flag + " needs the chain's joint values, got an empty list");
  if (items.size() > kMaxListEntries)
    throw InputError(flag + " takes at most " + std::to_string(kMaxListEntries) + " numbers, got " +
                     std::to_string(items.size()));
  std::vector<double> out;
  for (const auto& item : items) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || item.find('\0') != std::string::npos)
      throw InputError(flag + ": " + quoted(item) + " is not a number");
    out.push_back(v);
  }
  return out;
}

uint64_t parse_seed(const std::string& text) {
  const bool digits = !text.empty() && text.size() <= 20 && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits) throw InputError("--seed must be a whole number from 0 to 18446744073709551615, got " + quoted(text));
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (errno == ERANGE || end != text.c_str() + text.size())
    throw InputError("--seed must be a whole number from 0 to 18446744073709551615, got " + quoted(text));
  return static_cast<uint64_t>(v);
}

std::string num(double v, int digits) {
  const double a = std::fabs(v);
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
  return a == 0 || (a >= 1e-3 && a < 1e6) ? format_fixed(v, digits) : format_sci(v, digits);
}

}  // namespace armkin::cli
