// `armkin lesson`: runs every experiment of the lesson and writes the report directory (the spec's
// run, experiments::lesson::run_lesson_report), then prints each table with the lesson's figure
// beside ours.
#include "cmd_lesson.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cctype>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "armkin/experiments/lesson/lesson.hpp"
#include "armkin/experiments/lesson/report.hpp"
#include "armkin/files.hpp"
#include "armkin/mujoco/model.hpp"
#include "cli.hpp"
#include "declared.hpp"
#include "progress.hpp"

namespace armkin::cli {

namespace {

namespace lesson = experiments::lesson;
using lesson::Row;
using lesson::Section;

// While the report is made: SIGINT and SIGTERM say on stderr that it was not written, remove the
// temporary file being written, and end the process as the signal would. The CLI's, not the
// library's: a Python process keeps its own handlers.
char g_interrupt_message[4096] = "";  // a plain C string: the handler makes async-signal-safe calls only

void on_interrupt(int sig) {
  if (partial_output_file()[0]) unlink(partial_output_file());
  const ssize_t ignored = write(STDERR_FILENO, g_interrupt_message, std::strlen(g_interrupt_message));
  (void)ignored;
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

struct InterruptNote {
  explicit InterruptNote(const std::string& dir) {
    std::snprintf(g_interrupt_message, sizeof g_interrupt_message,
                  "armkin: interrupted: the report in %s was not written (no results.json)\n", dir.c_str());
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
  }
  ~InterruptNote() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  }
  InterruptNote(const InterruptNote&) = delete;
  InterruptNote& operator=(const InterruptNote&) = delete;
};

// The CLI's own options; the experiment's (seed, quick, seeds, out, render, timing) are declared
// (experiments::lesson_spec).
struct Options {
  std::string model;
  bool json = false;
};

void print_section(const Section& s, int k, int n) {
  fmt::print("\n== {}/{}  armkin {}  ({:.1f} s) {}\n", k, n, s.command, s.seconds,
             std::string(std::max<int>(0, 60 - static_cast<int>(s.command.size())), '='));
  if (!s.available) {
    fmt::print("  not in this build of armkin\n");
    return;
  }
  fmt::print("{}", s.terminal);
  if (!s.setting.empty()) fmt::print("  setting: {}\n", s.setting.text());
  if (!s.setting.damping_note.empty()) fmt::print("  damping_lambda: {}\n", s.setting.damping_note);
  fmt::print("\n  {:<46} {:>22}  {:<24} {:<40}\n", "lesson against ours", "lesson", "ours", "our spread (p10 to p90)");
  for (const auto& r : s.rows) {
    std::string v = experiments::verdict_of(r);
    if (r.compared && !r.agree && !r.by_design)
      for (char& c : v) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));  // the eye finds it
    fmt::print("  {:<46} {:>22}  {:<24} {:<40} {}\n", r.quantity, r.lesson, r.ours,
               r.spread ? experiments::spread_text(*r.spread) : "", v);
  }
  for (const auto& r : s.rows)
    if (!r.why.empty()) fmt::print("  {}: {}\n", r.quantity, r.why);
  if (s.why_shown()) fmt::print("  why: {}\n", s.why);
}

int run_lesson(const Options& opt, experiments::Args& args) {
  args.model = opt.model;
  const auto& spec = experiments::lesson_spec();
  experiments::LessonConfig config = spec.config(args);  // the values checked first
  check_model(opt.model, mj::ModelUse::kPhysics);  // the lesson runs settle: refuse before any output
  lesson::LessonRun run;
  {
    const InterruptNote interrupt_note(std::filesystem::path(config.out).string());
    Progress progress(experiments::kLessonSteps);
    config.on_step = [&progress](int, int, const std::string& command) { progress.step(command); };
    run = spec.run(config);  // the report's folder and files checked first, then the run and the report
  }
  const lesson::Report& report = run.built.report;
  const experiments::LessonResult& result = run.lesson;
  const nlohmann::json& results = run.results;
  const std::filesystem::path& dir = run.dir;
  const lesson::Built& built = run.built;

  if (opt.json) {
    print_json(results);
    return 0;
  }
  fmt::print("armkin lesson: every experiment of \"Your kinematics meets theirs\", the lesson's figures beside ours\n");
  fmt::print("  MuJoCo {}, model {}, seed {}, spreads over {} seeds ({} to {}){}\n", report.mujoco_version, report.model,
             config.seed, result.seeds, config.seed, config.seed + static_cast<uint64_t>(result.seeds) - 1,
             config.quick ? ", --quick" : "");
  int k = 0;
  for (const auto& s : report.sections) print_section(s, ++k, static_cast<int>(report.sections.size()));
  fmt::print("\n== the error ladder {}\n", std::string(50, '='));
  for (const auto& r : report.ladder)
    fmt::print("  {:<52} {:>16}  {:<14} {}\n", r.quantity, r.lesson, r.ours,
               r.compared ? (r.agree ? "agrees" : "differs") : "");
  fmt::print("\n  wrote {}/results.json, report.html, report.md, the SVG figures and {} pictures ({:.1f} s in all, "
             "{:.1f} s of it drawing the pictures)\n",
             dir.string(), built.pictures.size(), report.total_seconds, built.render_seconds);
  return 0;
}

}  // namespace

void add_lesson_command(Registry& reg) {
  auto* sub = reg.app->add_subcommand("lesson", "every experiment of the lesson, with a report directory");
  auto opt = std::make_shared<Options>();
  sub->add_option("--model", opt->model, kModelHelp)->check(not_empty("a file"));
  auto args = std::make_shared<experiments::Args>(experiments::lesson_spec().params());
  add_declared_options(sub, args);
  sub->add_flag("--json", opt->json, "print results.json on stdout instead of the tables");
  reg.on_run(sub, [opt, args] { return run_lesson(*opt, *args); });
}

}  // namespace armkin::cli
