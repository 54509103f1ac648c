// armkin: the command-line front end. Parses arguments, runs one experiment, prints a table or
// (with --json) one JSON object. Bad input: one line on stderr and exit code 2.
#include <algorithm>
#include <iostream>

#include "armkin/error.hpp"
#include "armkin/version.hpp"
#include "armkin/mujoco/messages.hpp"
#include "armkin/mujoco/version.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/params.hpp"
#include "cli.hpp"
#include "cmd_bench.hpp"
#include "cmd_break.hpp"
#include "cmd_calibrate.hpp"
#include "cmd_dynamics_diff.hpp"
#include "cmd_fk_diff.hpp"
#include "cmd_ik.hpp"
#include "cmd_jacobian_family.hpp"
#include "cmd_lesson.hpp"
#include "cmd_model_diff.hpp"
#include "cmd_render.hpp"
#include "cmd_settle_family.hpp"
#include "cmd_workspace.hpp"

int main(int argc, char** argv) {
  CLI::App app{"armkin: kinematics of a MuJoCo arm, verified against MuJoCo"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("armkin ") + armkin::kVersionString);
  std::function<int()> action;
  armkin::cli::Registry reg{&app, &action};
  armkin::cli::add_fk_diff_command(reg);
  armkin::cli::add_break_command(reg);
  armkin::cli::add_dynamics_diff_command(reg);
  armkin::cli::add_jacobian_family(reg);
  armkin::cli::add_settle_family(reg);
  armkin::cli::add_lesson_command(reg);
  armkin::cli::add_ik_command(reg);
  armkin::cli::add_bench_command(reg);
  armkin::cli::add_model_diff_commands(reg);
  armkin::cli::add_calibrate_command(reg);
  armkin::cli::add_workspace_command(reg);
  armkin::cli::add_render_command(reg);
  std::vector<std::string> names;
  for (auto* sub : app.get_subcommands({})) {
    names.push_back(sub->get_name());
    // Every option that takes a value refuses an empty one, which would read as "not given"
    // (--joint-map '', --holdout '' read as 0, --out '', a positional model path '').
    // The number lists (parse_numbers) already refuse '' with their own message.
    static const std::vector<std::string> own_check{"--target", "--from", "--eps", "--kp-list", "--swap"};
    for (auto* opt : sub->get_options())
      if (opt->get_type_size_max() > 0 &&
          std::find(own_check.begin(), own_check.end(), opt->get_name()) == own_check.end())
        opt->check(armkin::cli::not_empty("a value"));
  }
  // MuJoCo's own messages never reach stdout: its warnings are collected and printed on stderr
  // (each once) after a command that succeeded; its errors become bad-input errors.
  armkin::mj::MessageSink mujoco_messages;
  try {
    armkin::mj::check_linked_version();  // one MuJoCo's headers with another's library: stop at once
    // Before the command only --help and --version; the first other word is the command, and
    // an unknown one is a mistyped command: name the valid ones.
    for (int i = 1; i < argc; ++i) {
      const std::string word = argv[i];
      if (word == "-h" || word == "--help" || word == "--version") continue;
      if (!word.empty() && word[0] == '-')
        throw armkin::InputError("unknown option '" + word + "' before the command; options there: --help, --version; "
                                 "commands: " + armkin::join_names(names));
      if (std::find(names.begin(), names.end(), word) == names.end())
        throw armkin::InputError("unknown command '" + word + "'; commands: " + armkin::join_names(names));
      break;
    }
    app.parse(argc, argv);
    const int code = action ? action() : 0;
    // The loader's notes wait until the command has succeeded: an error is the only line.
    for (const auto& note : armkin::cli::held_notes()) std::cerr << "armkin: note: " << note << "\n";
    for (const auto& w : mujoco_messages.warnings()) std::cerr << "armkin: MuJoCo warning: " << w << "\n";
    return code;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::string msg = armkin::cli::one_line(e.what());
    // No subcommand chosen (`armkin`): list them.
    if (app.get_subcommands().empty()) msg += "; commands: " + armkin::join_names(names);
    std::cerr << "armkin: error: " << msg << "\n";
    return 2;
  } catch (const armkin::experiments::ParamError& e) {
    // The experiments layer names the parameter; the user typed its flag.
    std::cerr << "armkin: error: " << armkin::cli::one_line(armkin::cli::cli_message(e)) << "\n";
    return 2;
  } catch (const armkin::InputError& e) {
    std::cerr << "armkin: error: " << armkin::cli::one_line(e.what()) << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    // Memory sized by the input that the allocator refused: the request that asked for it.
    std::cerr << "armkin: error: " << armkin::cli::one_line(armkin::cli::cli_message(armkin::experiments::out_of_memory()))
              << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "armkin: internal error: " << armkin::cli::one_line(e.what()) << "\n";
    return 1;
  }
}
