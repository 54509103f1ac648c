// `armkin lesson`: runs every experiment of the lesson (experiments::run_lesson), prints each table
// with the lesson's figure beside ours, and writes the report directory (report.cpp).
#include "cmd_lesson.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>

#include "armkin/experiments/lesson/lesson.hpp"
#include "armkin/experiments/lesson/report.hpp"
#include "armkin/files.hpp"
#include "armkin/mujoco/model.hpp"
#include "cli.hpp"
#include "declared.hpp"
#include "file_io.hpp"
#include "progress.hpp"

namespace armkin::cli {

namespace {

namespace lesson = experiments::lesson;
using lesson::Row;
using lesson::Section;
using Clock = std::chrono::steady_clock;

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

// The CLI's own options; the shared ones (seed, quick, seeds) are declared (experiments::lesson_spec).
struct Options {
  std::string out = "lesson-report";
  std::string model;
  bool json = false;
  bool timing = false;  // wall-clock seconds in results.json (not deterministic)
  bool render = true;   // the pictures of the arm (MuJoCo's renderer); --no-render leaves them out
};

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double hundredths(double s) { return std::round(s * 100) / 100; }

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
  experiments::LessonConfig config = experiments::lesson_spec().config(args);  // the values checked first
  check_model(opt.model, mj::ModelUse::kPhysics);  // the lesson runs settle: refuse before any output
  const std::vector<InputFile> inputs = model_inputs("--model", opt.model);
  const auto dir = lesson::prepare_report_dir(opt.out, inputs);
  const InterruptNote interrupt_note(dir.string());
  const auto t0 = Clock::now();

  experiments::LessonResult result;
  {
    Progress progress(experiments::kLessonSteps);
    config.on_step = [&progress](int, int, const std::string& command) { progress.step(command); };
    result = experiments::run_lesson(config);
  }
  lesson::Built built = lesson::build_report(result, {opt.render, opt.timing});
  lesson::Report& report = built.report;
  report.total_seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  nlohmann::json results = built.results;
  if (opt.timing) {
    nlohmann::json seconds = nlohmann::json::object();
    for (const auto& s : report.sections) seconds[s.command] = hundredths(s.seconds);
    results["seconds"] = seconds;
    results["total_seconds"] = hundredths(report.total_seconds);
    results["seeds_seconds"] = hundredths(result.seeds_seconds);
    results["render_seconds"] = hundredths(built.render_seconds);
    results["cpu_seconds"] = hundredths(process_cpu_seconds());
    results["render_cpu_seconds"] = hundredths(built.render_cpu_seconds);
  }
  lesson::write_report(dir, built, results, inputs);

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
  sub->add_option("--out", opt->out, "report directory (created if missing; its parent must exist)")->capture_default_str();
  sub->add_option("--model", opt->model, kModelHelp)->check(not_empty("a file"));
  auto args = std::make_shared<experiments::Args>(experiments::lesson_spec().params());
  add_declared_options(sub, args);
  sub->add_flag("--json", opt->json, "print results.json on stdout instead of the tables");
  sub->add_flag("--timing", opt->timing, "add wall-clock seconds to results.json (they differ from run to run)");
  sub->add_flag("--no-render", [opt](int64_t) { opt->render = false; },
                "leave out the pictures of the arm (MuJoCo's renderer), e.g. to measure what they cost");
  reg.on_run(sub, [opt, args] { return run_lesson(*opt, *args); });
}

}  // namespace armkin::cli
