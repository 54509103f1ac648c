// Shared pieces of the armkin command line: options common to several subcommands, number
// parsing with one-line errors, and table/JSON output helpers.
#pragma once

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>  // fmt::join (in ranges.h since fmt 11)

#include <cstdio>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/error.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/run_info.hpp"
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
  std::string site;  // "" when not given (experiments::chain_spec resolves the default)
  std::string body;
  std::string joints;
  ChainSpec spec() const;
};

// A CLI11 check that refuses an empty value ("--model: needs a file, got an empty value").
CLI::Validator not_empty(const std::string& what);

// --model, --site, --body, --joints.
void add_chain_options(CLI::App* sub, ChainOptions& o);

// The --model help text (MJCF or URDF, the embedded SO-101 by default).
inline constexpr const char* kModelHelp =
    "MJCF or URDF file (default: the embedded SO-101 scene); missing meshes are dropped for kinematics";

// Reads the --model file as the command will load it (empty: the embedded model, nothing to say)
// and keeps the loader's notes for main, which prints them on stderr ("armkin: note: ...") once
// the command has succeeded, so that an error is the only line. Throws InputError
// here, before the command prints anything, for a file that is neither MJCF nor URDF, or, for
// physics, one whose mesh files are missing.
void check_model(const std::string& model, mj::ModelUse use);
// The notes check_model kept, in order.
const std::vector<std::string>& held_notes();
// An error message on one line: a newline (in a file name, say) shows as \n.
std::string one_line(const std::string& text);

// What every experiment command takes besides its own options: the chain and --json. Shared
// between the options (filled while parsing) and the command's action.
struct CommandOptions {
  ChainOptions chain;
  bool json = false;
  mj::ModelUse use = mj::ModelUse::kKinematics;  // kPhysics for settle, kp-sweep, ladder
  // An experiment config's `model` and `chain`, from the chain options, after check_model.
  template <class Config>
  void apply(Config& cfg) const {
    cfg.chain = chain.spec();  // the chain options' own errors before the model is read
    check_model(chain.model, use);
    cfg.model = chain.model;
  }
};
// Adds the chain options to sub (--json comes later, with add_json_flag, so that it is listed
// after the command's own options).
std::shared_ptr<CommandOptions> add_command_options(CLI::App* sub);
void add_json_flag(CLI::App* sub, CommandOptions& o);
// --seed S (default 1).
void add_seed_option(CLI::App* sub, uint64_t& seed);

// parse_numbers, split_names, parse_direction, parse_seed and num() are in parse.hpp.

// Every result's JSON is the experiments layer's (armkin/experiments/json.hpp).
using experiments::to_json;

// Runs f; a library InputError it throws gets `flag` in front, so that the user learns which
// option was wrong (the library does not know the command line).
template <class F>
auto with_flag(const std::string& flag, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    throw InputError(flag + ": " + e.what());
  }
}

// Tables are written into a fmt::memory_buffer, never straight to stdout, so that `lesson` can put
// the very same text into its report. print_text runs write on a fresh buffer and prints it.
template <class F>
void print_text(F&& write) {
  fmt::memory_buffer out;
  write(out);
  std::fwrite(out.data(), 1, out.size(), stdout);
}

// Prints one JSON object on stdout.
void print_json(const nlohmann::json& j);

// "1.23e-16" style, for magnitudes that span many decades.
std::string sci(double v, int digits = 2);

}  // namespace armkin::cli
