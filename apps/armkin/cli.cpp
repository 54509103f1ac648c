#include "cli.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "armkin/error.hpp"
#include "armkin/text.hpp"

namespace armkin::cli {

ChainSpec ChainOptions::spec() const {
  // Empty means not given: the parse refuses an empty value (not_empty).
  const auto given = [](const std::string& v) { return v.empty() ? std::nullopt : std::optional<std::string>(v); };
  return experiments::chain_spec(given(site), given(body), joints.empty() ? std::nullopt : std::optional(split_names(joints)));
}

// An empty value would otherwise read as "not given" (the default model, the site, every joint).
CLI::Validator not_empty(const std::string& what) {
  return CLI::Validator(
      [what](std::string& v) { return v.empty() ? "needs " + what + ", got an empty value" : std::string(); },
      "", "not empty");
}

void add_chain_options(CLI::App* sub, ChainOptions& o) {
  sub->add_option("--model", o.model, kModelHelp)->check(not_empty("a file"));
  sub->add_option("--site", o.site, "end-frame site")->default_str(ChainSpec{}.site)->check(not_empty("a site name"));
  sub->add_option("--body", o.body, "end-frame body (instead of --site)")->check(not_empty("a body name"));
  sub->add_option("--joints", o.joints, "comma-separated chain joints (default: all on the path)")
      ->check(not_empty("joint names"));
}

namespace {
std::vector<std::string>& notes() {
  static std::vector<std::string> held;
  return held;
}
}  // namespace

void check_model(const std::string& model, mj::ModelUse use) {
  if (model.empty()) return;
  for (const auto& note : mj::prepare_model_file(model, {use}).edits.notes) notes().push_back(note);
}

const std::vector<std::string>& held_notes() { return notes(); }

std::string one_line(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else
      out += c;
  }
  return out;
}

std::shared_ptr<CommandOptions> add_command_options(CLI::App* sub) {
  auto o = std::make_shared<CommandOptions>();
  add_chain_options(sub, o->chain);
  return o;
}

void add_json_flag(CLI::App* sub, CommandOptions& o) { sub->add_flag("--json", o.json, "print one JSON object"); }

void add_seed_option(CLI::App* sub, uint64_t& seed) {
  // Parsed by parse_seed: CLI11 would clamp 99999999999999999999999 to 2^64-1 without a word.
  sub->add_option_function<std::string>(
         "--seed", [&seed](const std::string& text) { seed = parse_seed(text); }, "random seed")
      ->default_str(std::to_string(seed));
}

void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << "\n"; }

std::string sci(double v, int digits) { return format_sci(v, digits); }

}  // namespace armkin::cli
