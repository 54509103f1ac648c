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
#include "parse.hpp"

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

// A CLI11 check that refuses an empty value ("--model: needs a file, got an empty value").
CLI::Validator not_empty(const std::string& what);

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

// parse_numbers, split_names, parse_direction, parse_seed and num() are in parse.hpp.

// Prints one JSON object on stdout.
void print_json(const nlohmann::json& j);

// "1.23e-16" style, for magnitudes that span many decades.
std::string sci(double v, int digits = 2);
// A millimetre figure: "0.22 mm".
std::string mm(double metres, int digits = 2);

}  // namespace armkin::cli
