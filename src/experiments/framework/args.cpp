// The parameters' text as typed values: the parsers, the getters and the marked messages, the
// same for every face.
#include "armkin/experiments/params.hpp"
#include "armkin/experiments/limits.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>


namespace armkin::experiments {

const char* to_string(ArgKind kind) {
  switch (kind) {
    case ArgKind::kFlag: return "flag";
    case ArgKind::kInt: return "int";
    case ArgKind::kSeed: return "seed";
    case ArgKind::kReal: return "real";
    case ArgKind::kText: return "text";
    case ArgKind::kNumbers: return "numbers";
    case ArgKind::kVec3: return "vec3";
    case ArgKind::kNames: return "names";
    case ArgKind::kChoice: return "choice";
    case ArgKind::kDirection: return "direction";
  }
  return "?";
}

Param ik_method_param(std::string help) {
  Param p{"method", ArgKind::kChoice, "default", "", 0, 0, {"default", "dls"}, std::move(help)};
  p.choice_what = "IK method";
  p.choice_plural = "methods";
  return p;
}

const Param* ExperimentParams::find(const std::string& name) const {
  for (const auto& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

std::string ExperimentParams::python_name() const {
  std::string n = command;
  for (char& c : n)
    if (c == '-') c = '_';
  return n == "break" ? "break_" : n;
}

namespace {
bool is_param_name(std::string_view name) {
  return !name.empty() && name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") == std::string_view::npos;
}
}  // namespace

std::string param_mark(std::string_view name) {
  std::string m(1, kMarkOpen);
  m += name;
  m += kMarkClose;
  return m;
}

std::string marks_of(std::string_view declared) {
  std::string out;
  size_t i = 0;
  while (i < declared.size()) {
    const size_t open = declared.find('{', i);
    const size_t close = open == std::string_view::npos ? open : declared.find('}', open);
    if (close == std::string_view::npos) {
      out += declared.substr(i);
      break;
    }
    out += declared.substr(i, open - i);
    const std::string_view name = declared.substr(open + 1, close - open - 1);
    if (!is_param_name(name)) {
      out += '{';  // not a mark (a brace of the text): kept as written
      i = open + 1;
      continue;
    }
    out += param_mark(name);
    i = close + 1;
  }
  return out;
}

std::string render_marked(const std::string& marked, const ParamSpelling& spell) {
  std::string out;
  size_t i = 0;
  while (i < marked.size()) {
    const char c = marked[i];
    const size_t close = c == kMarkOpen ? marked.find(kMarkClose, i + 1) : std::string::npos;
    const std::string name = close == std::string::npos ? "" : marked.substr(i + 1, close - i - 1);
    if (!is_param_name(name)) {
      out += c == kMarkOpen || c == kMarkClose ? '?' : c;  // a stray mark character is not shown raw
      ++i;
      continue;
    }
    if (!spell) {
      out += name;
    } else {
      Param p;
      p.name = name;
      for (const auto& e : registry())
        if (const Param* d = e.params().find(name)) {
          p = *d;
          break;
        }
      out += spell(p);
    }
    i = close + 1;
  }
  return out;
}

ParamError::ParamError(const std::string& marked) : InputError(render_marked(marked)), marked_(marked) {}
ParamError ParamError::exact(const std::string& marked) { return ParamError(marked); }

std::string printable(const std::string& s) {
  std::string out;
  for (char c : s) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
  return out;
}

std::string quoted(const std::string& s) {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "'" + std::string&&.
  std::string out = "'";
  out += printable(s.substr(0, 40));
  if (s.size() > 40) out += "...";
  out += '\'';
  return out;
}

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

std::vector<double> parse_numbers(const std::string& text, const std::string& name, size_t expected) {
  const std::string flag = param_mark(name);
  const std::vector<std::string> items = split_names(text);
  if (items.empty()) throw ParamError(flag + " needs at least one number, got an empty list");
  if (items.size() > kMaxListEntries)
    throw ParamError(flag + " takes at most " + std::to_string(kMaxListEntries) + " numbers, got " +
                     std::to_string(items.size()));
  std::vector<double> out;
  for (const auto& item : items) {
    if (item.empty()) throw ParamError(flag + ": '' is not a number (an empty entry in " + quoted(text) + ")");
    // strtod also reads hex floats, "nan(...)" and "infinity"; the checks below refuse the last
    // two, and a hex float is a number.
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(item.c_str(), &end);
    if (end != item.c_str() + item.size() || item.find('\0') != std::string::npos)
      throw ParamError(flag + ": " + quoted(item) + " is not a number");
    if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1))
      throw ParamError(flag + ": " + quoted(item) + " is not a finite number");
    out.push_back(v);
  }
  if (expected > 0 && out.size() != expected)
    throw ParamError(flag + " needs " + std::to_string(expected) + " numbers, got " + std::to_string(out.size()));
  return out;
}

IkDirection parse_direction(const std::string& text, const std::string& name) {
  const std::string flag = param_mark(name);
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw ParamError(flag + " takes AXIS:DX,DY,DZ (axis x, y or z), got " + quoted(text));
  const std::string axis = text.substr(0, colon);
  IkDirection d;
  d.axis = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
  if (d.axis < 0) throw ParamError("unknown axis " + quoted(axis) + " in " + flag + "; axes: x, y, z");
  const auto v = parse_numbers(text.substr(colon + 1), name, 3);
  d.direction_W = {v[0], v[1], v[2]};
  check_direction(d, name);
  return d;
}

uint64_t parse_seed(const std::string& text, const std::string& name) {
  const std::string msg =
      param_mark(name) + " must be a whole number from 0 to 18446744073709551615, got " + quoted(text);
  const bool digits = !text.empty() && text.size() <= 20 && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits) throw ParamError(msg);
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (errno == ERANGE || end != text.c_str() + text.size()) throw ParamError(msg);
  return static_cast<uint64_t>(v);
}

ChainSpec chain_spec(const std::optional<std::string>& site, const std::optional<std::string>& body,
                     const std::optional<std::vector<std::string>>& joints) {
  if (site && body) throw ParamError("give {site} or {body}, not both"_marks);
  if (site && site->empty()) throw ParamError("{site} is empty; give a site name (or {body})"_marks);
  if (body && body->empty()) throw ParamError("{body} is empty; give a body name"_marks);
  ChainSpec spec;
  if (site) spec.site = *site;
  if (body) spec.body = *body;
  if (joints) {
    if (joints->empty()) throw ParamError("{joints} is empty; give joint names, or none for every joint on the path"_marks);
    for (const auto& j : *joints)
      if (j.empty()) throw ParamError("{joints}: an empty joint name; give joint names"_marks);
    spec.joints = *joints;
  }
  return spec;
}

void Args::set(const std::string& name, std::string text) {
  param(name);
  given_[name] = std::move(text);
}

bool Args::given(const std::string& name) const {
  param(name);
  return given_.count(name) > 0;
}

const Param& Args::param(const std::string& name) const {
  const Param* p = decl_->find(name);
  if (!p) throw std::logic_error(decl_->command + " declares no parameter '" + name + "'");
  return *p;
}

std::string Args::value(const Param& p) const {
  const auto it = given_.find(p.name);
  if (it != given_.end()) return it->second;
  if (p.optional) throw std::logic_error(decl_->command + ": optional parameter '" + p.name + "' read without a value");
  return p.default_text;
}

bool Args::flag(const std::string& name) const {
  const Param& p = param(name);
  const auto it = given_.find(p.name);
  return it != given_.end() ? it->second != "false" : p.default_text == "true";
}

int64_t Args::integer(const std::string& name) const {
  const Param& p = param(name);
  const std::string t = value(p);
  const std::string range =
      p.min != 0 || p.max != 0 ? " from " + std::to_string(static_cast<int64_t>(p.min)) + " to " +
                                     std::to_string(static_cast<int64_t>(p.max))
                               : "";
  const size_t start = !t.empty() && t[0] == '-' ? 1 : 0;
  const bool digits = t.size() > start && t.size() <= 19 && t.find_first_not_of("0123456789", start) == std::string::npos;
  if (!digits) throw ParamError(param_mark(name) + " must be a whole number" + range + ", got " + quoted(t));
  const long long v = std::strtoll(t.c_str(), nullptr, 10);
  if (range.size() && (v < p.min || v > p.max))
    throw ParamError(param_mark(name) + " must be" + range + ", got " + std::to_string(v));
  return v;
}

uint64_t Args::seed(const std::string& name) const { return parse_seed(value(param(name)), name); }

double Args::real(const std::string& name) const {
  const std::string t = value(param(name));
  if (split_names(t).size() > 1) throw ParamError(param_mark(name) + " takes one number, got " + quoted(t));
  return parse_numbers(t, name, 1)[0];
}

double Args::number(const std::string& name) const {
  const std::string t = value(param(name));
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size() || t.find('\0') != std::string::npos)
    throw ParamError(param_mark(name) + ": " + quoted(t) + " is not a number");
  return v;
}

std::string Args::text(const std::string& name) const { return value(param(name)); }

std::string Args::choice(const std::string& name) const {
  const Param& p = param(name);
  const std::string t = value(p);
  for (const auto& c : p.choices)
    if (c == t) return t;
  if (p.choice_what.empty())
    throw ParamError("unknown " + param_mark(name) + " " + quoted(t) + "; choices: " + join_names(p.choices));
  std::string choices;
  for (size_t i = 0; i < p.choices.size(); ++i) {
    choices += (i ? ", " : "") + p.choices[i];
    if (i < p.choice_notes.size() && !p.choice_notes[i].empty()) choices += " (" + p.choice_notes[i] + ")";
  }
  // parse_name's words (armkin/text.hpp; params_test holds them equal).
  throw ParamError(param_mark(name) + ": unknown " + p.choice_what + " '" + printable(t) + "'; " + p.choice_plural + ": " + choices);
}

std::vector<double> Args::numbers(const std::string& name) const { return parse_numbers(value(param(name)), name); }

Vec3 Args::vec3(const std::string& name) const {
  const auto v = parse_numbers(value(param(name)), name, 3);
  return {v[0], v[1], v[2]};
}

std::vector<std::string> Args::names(const std::string& name) const { return split_names(value(param(name))); }

IkDirection Args::direction(const std::string& name) const { return parse_direction(value(param(name)), name); }

}  // namespace armkin::experiments
