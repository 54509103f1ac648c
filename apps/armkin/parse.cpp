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
  // A flag whose default is true is turned off: --no-render.
  const bool negated = p.kind == experiments::ArgKind::kFlag && p.default_text == "true";
  std::string f = (negated ? "--no-" : "--") + (!n.empty() && n.back() == '_' ? n.substr(0, n.size() - 1) : n);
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

uint64_t parse_seed(const std::string& text) {
  return as_flag("--seed", [&](const std::string& name) { return experiments::parse_seed(text, name); });
}

}  // namespace armkin::cli
