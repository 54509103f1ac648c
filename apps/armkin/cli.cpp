#include "cli.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "armkin/error.hpp"

namespace armkin::cli {

ChainSpec ChainOptions::spec() const {
  ChainSpec s;
  s.site = site;
  s.body = body;
  s.joints = split_names(joints);
  return s;
}

void add_chain_options(CLI::App* sub, ChainOptions& o) {
  sub->add_option("--model", o.model, kModelHelp);
  auto* site = sub->add_option("--site", o.site, "end-frame site")->capture_default_str();
  auto* body = sub->add_option("--body", o.body, "end-frame body (instead of --site)");
  site->excludes(body);
  sub->add_option("--joints", o.joints, "comma-separated chain joints (default: all on the path)");
}

void check_model(const std::string& model, mj::ModelUse use) {
  if (model.empty()) return;
  for (const auto& note : mj::prepare_model_file(model, {use}).edits.notes) std::cerr << "armkin: note: " << note << "\n";
}

std::shared_ptr<CommandOptions> add_command_options(CLI::App* sub) {
  auto o = std::make_shared<CommandOptions>();
  add_chain_options(sub, o->chain);
  return o;
}

void add_json_flag(CLI::App* sub, CommandOptions& o) { sub->add_flag("--json", o.json, "print one JSON object"); }

void add_seed_option(CLI::App* sub, uint64_t& seed) {
  sub->add_option("--seed", seed, "random seed")->capture_default_str();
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

std::vector<double> parse_numbers(const std::string& text, const std::string& flag, size_t expected) {
  const std::vector<std::string> items = split_names(text);
  if (items.empty()) throw InputError(flag + " needs at least one number, got an empty list");
  std::vector<double> out;
  for (const auto& item : items) {
    char* end = nullptr;
    errno = 0;
    const double v = item.empty() ? 0 : std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size())
      throw InputError(flag + ": '" + item + "' is not a number");
    if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1))
      throw InputError(flag + ": '" + item + "' is not a finite number");
    out.push_back(v);
  }
  if (expected > 0 && out.size() != expected)
    throw InputError(flag + " needs " + std::to_string(expected) + " numbers, got " + std::to_string(out.size()));
  return out;
}

nlohmann::json to_json(const experiments::RunInfo& run) {
  return {{"model", run.model},
          {"end_frame", run.end_frame},
          {"joints", run.joints},
          {run.items == experiments::RunInfo::Items::kPoses ? "poses" : "targets", run.count},
          {"seed", run.seed}};
}

void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << "\n"; }

std::string sci(double v, int digits) { return fmt::format("{:.{}e}", v, digits); }

std::string mm(double metres, int digits) { return fmt::format("{:.{}f} mm", metres * 1e3, digits); }

}  // namespace armkin::cli
