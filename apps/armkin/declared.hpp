// The CLI face of the declared experiments (armkin/experiments/params.hpp): one generic loop
// registers a command's options from its declaration, each value kept as the text typed.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>

#include "armkin/experiments/params.hpp"
#include "cli.hpp"

namespace armkin::cli {

// Adds an option (or flag) per declared parameter, in the declared order; the values land in
// *args as text, parsed and checked by the experiments layer when the command runs. Returns the
// options by parameter name, for a command's excludes/needs.
std::map<std::string, CLI::Option*> add_declared_options(CLI::App* sub, const std::shared_ptr<experiments::Args>& args);

// A declared experiment's subcommand before its own options and --json: the chain options (the
// model's use by the declaration) and the declared ones, the values landing in *args.
struct DeclaredSubcommand {
  CLI::App* sub;
  std::shared_ptr<experiments::Args> args;
  std::shared_ptr<CommandOptions> opts;
  std::map<std::string, CLI::Option*> options;  // by parameter name
};
inline DeclaredSubcommand add_declared_subcommand(Registry& reg, const experiments::ExperimentParams& decl) {
  DeclaredSubcommand d{reg.app->add_subcommand(decl.command, decl.help), std::make_shared<experiments::Args>(decl),
                       nullptr, {}};
  d.opts = add_command_options(d.sub);
  if (decl.physics) d.opts->use = mj::ModelUse::kPhysics;
  d.options = add_declared_options(d.sub, d.args);
  return d;
}

// A declared experiment's subcommand: the chain options, the declared ones, --json. With --json
// it prints experiments::run_experiment's object (what Python returns); else table(args, out)
// writes the table. Returns the declared options by name (for excludes/needs).
template <class Table>
std::map<std::string, CLI::Option*> add_declared_command(Registry& reg, const experiments::ExperimentParams& decl,
                                                         Table table) {
  const auto [sub, args, opts, options] = add_declared_subcommand(reg, decl);
  add_json_flag(sub, *opts);
  const std::string command = decl.command;
  reg.on_run(sub, [=] {
    opts->apply(*args);
    if (opts->json)
      print_json(experiments::run_experiment(command, *args));
    else
      print_text([&](fmt::memory_buffer& out) { table(*args, out); });
    return 0;
  });
  return options;
}

// A declared experiment's subcommand that prints its own way: the chain options, the declared
// ones and --json; when it runs, body(config, opts, args) gets the spec's config read from the
// values typed (every check of the spec done) and returns the exit code.
template <class Spec, class Body>
CLI::App* add_spec_command(Registry& reg, const Spec& spec, Body body) {
  const auto [sub, args, opts, options] = add_declared_subcommand(reg, spec.params());
  add_json_flag(sub, *opts);
  reg.on_run(sub, [=, &spec] {
    opts->apply(*args);
    return body(spec.config(*args), *opts, *args);
  });
  return sub;
}

// The result as JSON with --json, else the table that table(out) writes.
template <class Table>
int emit_json_or_table(bool json, const nlohmann::json& j, Table table) {
  if (json)
    print_json(j);
  else
    print_text([&](fmt::memory_buffer& out) { table(out); });
  return 0;
}

}  // namespace armkin::cli
