#include "parse.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "armkin/error.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/spatial.hpp"
#include "armkin/text.hpp"

namespace armkin::cli {

namespace {
using experiments::quoted;

// The experiments layer's parsers name the parameter; a flag's text gets the flag back.
template <class F>
auto as_flag(const std::string& flag, F&& f) -> decltype(f(std::string())) {
  std::string name = flag.rfind("--", 0) == 0 ? flag.substr(2) : flag;
  for (char& c : name)
    if (c == '-') c = '_';
  try {
    return f(name);
  } catch (const experiments::ParamError& e) {
    throw InputError(cli_message(e));
  }
}
}  // namespace

std::string flag_spelling(const experiments::Param& p) {
  if (!p.positional.empty()) return p.positional;
  const std::string& n = p.name;
  std::string f = "--" + (!n.empty() && n.back() == '_' ? n.substr(0, n.size() - 1) : n);
  for (char& c : f)
    if (c == '_') c = '-';
  return f;
}

std::string cli_message(const experiments::ParamError& e) { return experiments::render_marked(e.marked(), flag_spelling); }

std::vector<std::string> split_names(const std::string& text) { return experiments::split_names(text); }

std::vector<double> parse_numbers(const std::string& text, const std::string& flag, size_t expected) {
  return as_flag(flag, [&](const std::string& name) { return experiments::parse_numbers(text, name, expected); });
}

experiments::IkDirection parse_direction(const std::string& text) {
  return as_flag("--direction", [&](const std::string& name) { return experiments::parse_direction(text, name); });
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
  return as_flag("--seed", [&](const std::string& name) { return experiments::parse_seed(text, name); });
}

std::string num(double v, int digits) {
  const double a = std::fabs(v);
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
  return a == 0 || (a >= 1e-3 && a < 1e6) ? format_fixed(v, digits) : format_sci(v, digits);
}

}  // namespace armkin::cli
