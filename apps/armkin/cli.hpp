// Shared pieces of the armkin command line: options common to several subcommands, number
// parsing with one-line errors, and table/JSON output helpers.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "armkin/chain.hpp"

namespace armkin::cli {

// What a subcommand registers: its CLI11 app and the action run after parsing. The action
// returns the process exit code.
struct Registry {
  CLI::App* app;
  std::function<int()>* action;
  // Registers `sub`'s action (replaces any earlier one: only one subcommand runs).
  void on_run(CLI::App* sub, std::function<int()> run) {
    sub->callback([this, run] { *action = run; });
  }
};

struct ChainOptions {
  std::string model;
  std::string site = "gripperframe";
  std::string body;
  std::string joints;
  ChainSpec spec() const;
};

// --model, --site, --body, --joints.
void add_chain_options(CLI::App* sub, ChainOptions& o);

// What every experiment command takes besides its own options: the chain and --json. Shared
// between the options (filled while parsing) and the command's action.
struct CommandOptions {
  ChainOptions chain;
  bool json = false;
  // An experiment config's `model` and `chain`, from the chain options.
  template <class Config>
  void apply(Config& cfg) const {
    cfg.model = chain.model;
    cfg.chain = chain.spec();
  }
};
// Adds the chain options to sub (--json comes later, with add_json_flag, so that it is listed
// after the command's own options).
std::shared_ptr<CommandOptions> add_command_options(CLI::App* sub);
void add_json_flag(CLI::App* sub, CommandOptions& o);
// --seed S (default 1).
void add_seed_option(CLI::App* sub, uint64_t& seed);

// Parses a comma-separated list of finite numbers for `flag`. Throws InputError (naming the flag
// and the bad entry) on an empty list, a non-numeric entry or a non-finite value; with
// expected > 0, also on a different count.
std::vector<double> parse_numbers(const std::string& text, const std::string& flag, size_t expected = 0);
std::vector<std::string> split_names(const std::string& text);

// Prints one JSON object on stdout.
void print_json(const nlohmann::json& j);

// "1.23e-16" style, for magnitudes that span many decades.
std::string sci(double v, int digits = 2);
// A millimetre figure: "0.22 mm".
std::string mm(double metres, int digits = 2);

// Each command module adds its subcommands.
void add_fk_commands(Registry& reg);
void add_jacobian_commands(Registry& reg);
void add_settle_commands(Registry& reg);
void add_lesson_commands(Registry& reg);
void add_ik_commands(Registry& reg);
void add_bench_commands(Registry& reg);
void add_workspace_commands(Registry& reg);

}  // namespace armkin::cli
