// A field's default as the CLI's text, and the bounds of a real parameter.
#include "armkin/experiments/framework/field.hpp"

#include <charconv>
#include <cmath>

namespace armkin::experiments {

std::string default_text(bool v) { return v ? "true" : ""; }
std::string default_text(int64_t v) { return std::to_string(v); }
std::string default_text(uint64_t v) { return std::to_string(v); }

std::string default_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // the shortest text that reads back as v
  return std::string(buf, r.ptr);
}

std::string default_text(const std::string& v) { return v; }

std::string default_text(const std::vector<double>& v) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) out += ',';
    out += default_text(v[i]);
  }
  return out;
}

std::string default_text(const Vec3& v) { return default_text(std::vector<double>(v.begin(), v.end())); }

std::string default_text(const std::vector<std::string>& v) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? "," : "") + v[i];
  return out;
}

std::string default_text(const IkDirection& v) {
  return std::string(1, "xyz"[v.axis]) + ":" + default_text(v.direction_W);
}

void check_real_bounds(const std::string& name, double v, std::optional<double> lo, std::optional<double> hi) {
  if (lo && hi && (v < *lo || v > *hi))
    throw ParamError(param_mark(name) + " must be from " + default_text(*lo) + " to " + default_text(*hi) + ", got " +
                     default_text(v));
  if (lo && !hi && v < *lo)
    throw ParamError(param_mark(name) + " must be at least " + default_text(*lo) + ", got " + default_text(v));
}

void check_int_bounds(const std::string& name, long long v, long long lo, long long hi) {
  if (v < lo || v > hi)  // Args::integer's words
    throw ParamError(param_mark(name) + " must be from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                     std::to_string(v));
}

}  // namespace armkin::experiments
