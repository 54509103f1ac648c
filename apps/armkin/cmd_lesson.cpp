// `armkin lesson`: runs every experiment of the lesson with its defaults, in the lesson's order,
// prints each table with the lesson's figure beside ours, and writes the report directory.
#include "cmd_lesson.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <iostream>
#include <optional>

#include "armkin/error.hpp"
#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/lesson.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/mujoco/png.hpp"
#include "armkin/mujoco/render.hpp"
#include "cli.hpp"
#include "cmd_break.hpp"
#include "cmd_fk_diff.hpp"
#include "cmd_ik.hpp"
#include "cmd_jacobian_family.hpp"
#include "cmd_render.hpp"
#include "cmd_settle_family.hpp"
#include "cmd_workspace.hpp"
#include "report_html.hpp"
#include "svg.hpp"

namespace armkin::cli {

namespace {

namespace fs = std::filesystem;
using lesson::Figure;
using lesson::Row;
using lesson::Section;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU seconds of the whole process (every thread, llvmpipe's included): what the pictures cost
// on a machine shared with other work, where wall time says more about the neighbours.
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Options {
  std::string out = "lesson-report";
  std::string model;
  uint64_t seed = 1;
  bool quick = false;
  bool json = false;
  bool timing = false;  // wall-clock seconds in results.json (not deterministic)
  bool render = true;   // the pictures of the arm (MuJoCo's renderer); --no-render leaves them out
};

// The counts of the lesson's defaults, and the --quick ones (a few seconds in all).
struct Counts {
  int fk_poses, break_poses, eps_poses, jac_poses, rank_poses, ik_targets, settle_targets, sweep_targets;
  int64_t workspace_samples;
  double workspace_voxel;  // m
};
Counts counts_for(bool quick) {
  if (quick) return {200, 200, 20, 100, 100, 40, 16, 8, 200'000, 0.01};
  return {2000, 2000, 200, 2000, 2000, 200, 200, 200, 20'000'000, 0.005};
}

// ---- progress on stderr ----------------------------------------------------------------------

// Runs each experiment on a worker thread while the main thread draws a bar on stderr, but only
// when stderr is a terminal and only once an experiment has run for a second.
class Progress {
 public:
  Progress(int total, bool enabled) : total_(total), enabled_(enabled) {}

  template <class F>
  auto run(const std::string& name, F&& f) -> decltype(f()) {
    ++done_;
    if (!enabled_) return f();
    const auto t0 = Clock::now();
    auto fut = std::async(std::launch::async, std::forward<F>(f));
    bool drawn = false;
    while (fut.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready) {
      const double t = seconds_since(t0);
      if (t < 1.0) continue;
      draw(name, t);
      drawn = true;
    }
    if (drawn) std::fputs("\r\033[K", stderr);
    return fut.get();
  }

 private:
  void draw(const std::string& name, double t) {
    constexpr int kWidth = 24;
    const int filled = kWidth * (done_ - 1) / std::max(total_, 1);
    static const char* const kSpin = "|/-\\";
    const int spin = static_cast<int>(t * 8) % 4;
    std::fprintf(stderr, "\r\033[K[%s%c%s] %d/%d %s  %.1f s", std::string(filled, '#').c_str(), kSpin[spin],
                 std::string(kWidth - filled - 1, '.').c_str(), done_, total_, name.c_str(), t);
    std::fflush(stderr);
  }
  int total_, done_ = 0;
  bool enabled_;
};

// ---- comparison rows -------------------------------------------------------------------------

std::string metres(double v) {
  if (!std::isfinite(v)) return "-";
  if (v == 0) return "0 m (bit-identical)";
  const double a = std::abs(v);
  if (a >= 1) return fmt::format("{:.3f} m", v);
  if (a >= 1e-5) return fmt::format("{:.3g} mm", v * 1e3);
  return sci(v) + " m";
}

// Agreement of two positive figures within a factor.
Row compare(std::string quantity, double lesson, double ours, double factor, std::string lesson_text = "",
            std::string ours_text = "") {
  Row r{std::move(quantity), lesson_text.empty() ? metres(lesson) : lesson_text,
        ours_text.empty() ? metres(ours) : ours_text, true, false};
  r.agree = lesson > 0 && ours > 0 && std::max(lesson / ours, ours / lesson) <= factor;
  return r;
}
Row ours_only(std::string quantity, std::string ours, std::string lesson = "-") {
  return {std::move(quantity), std::move(lesson), std::move(ours), false, true};
}
Row count_row(std::string quantity, int lesson, int ours, int tolerance) {
  return {std::move(quantity), std::to_string(lesson), std::to_string(ours), true,
          std::abs(lesson - ours) <= tolerance};
}
// "145 of 198" against "130 of 200": agreement of the shares, within tolerance(expected count).
Row share_row(std::string quantity, int lesson, int lesson_of, int ours, int ours_of,
              const std::function<int(int)>& tolerance) {
  const int expected = static_cast<int>(std::lround(static_cast<double>(lesson) * ours_of / lesson_of));
  return {std::move(quantity), fmt::format("{} of {}", lesson, lesson_of), fmt::format("{} of {}", ours, ours_of),
          true, std::abs(ours - expected) <= tolerance(expected)};
}

// The lesson's figures come from one table (armkin/experiments/lesson.hpp), never from literals here.
using experiments::LessonFigureId;
const experiments::LessonFigure& lesson_fig(LessonFigureId id) { return experiments::lesson_figure(id); }

// A figure of ours against the lesson's, agreeing within the table's factor.
Row compare_to(std::string quantity, LessonFigureId id, double ours, std::string lesson_text = "",
               std::string ours_text = "") {
  const auto& f = lesson_fig(id);
  return compare(std::move(quantity), f.value, ours, f.tolerance, std::move(lesson_text), std::move(ours_text));
}

// A count against the lesson's share ("145 of 198"), within the table's fraction of the count the
// share predicts for our sample, and at least its min_count.
Row share_of(std::string quantity, LessonFigureId id, LessonFigureId of, int ours, int ours_of) {
  const auto& f = lesson_fig(id);
  const double fraction = f.tolerance;
  const int at_least = f.min_count;
  return share_row(std::move(quantity), static_cast<int>(f.value), static_cast<int>(lesson_fig(of).value), ours,
                   ours_of, [fraction, at_least](int expected) {
                     return std::max(at_least, static_cast<int>(expected * fraction + 1e-9));
                   });
}

Figure make_figure(std::string file, std::string caption, std::string svg) {
  Figure f;
  f.file = std::move(file);
  f.caption = std::move(caption);
  f.svg = std::move(svg);
  return f;
}

svg::Series series(std::string name, std::string color = "", bool dashed = false) {
  svg::Series s;
  s.name = std::move(name);
  s.color = std::move(color);
  s.dashed = dashed;
  return s;
}
svg::Axis axis(std::string title, bool log, double min = NAN, double max = NAN) {
  svg::Axis a;
  a.title = std::move(title);
  a.log = log;
  a.min = min;
  a.max = max;
  return a;
}
svg::Group group(std::string name, std::vector<double> values, std::string color) {
  svg::Group g;
  g.name = std::move(name);
  g.values = std::move(values);
  g.color = std::move(color);
  return g;
}

// The figures of the ladder, collected as the experiments run.
struct LadderFigures {
  double geometry = NAN, fd = NAN, servo = NAN, contact = NAN, broken = NAN;
  // settle's default setting (home start, default solver) at the model's kp, from the kp sweep's
  // row, for the gravity-compensation section: its targets, free and floor medians.
  int default_targets = 0;
  double default_free = NAN, default_contact = NAN;
};

// Everything one run shares.
struct Run {
  Options opt;
  Counts n{};
  Progress* progress = nullptr;
  nlohmann::json experiments = nlohmann::json::object();
  nlohmann::json timing = nlohmann::json::object();
  std::vector<Section> sections;
  LadderFigures ladder;

  // The pictures of the arm: one renderer for the run (its OpenGL and MuJoCo contexts are most of
  // a picture's cost), made at the first picture, on the main thread that draws them all.
  static constexpr int kPictureWidth = 640, kPictureHeight = 480;
  std::optional<mj::Arm> arm;
  std::unique_ptr<mj::Renderer> renderer;
  double render_seconds = 0, render_cpu_seconds = 0;
  std::vector<std::string> pictures;  // file names, in the order drawn
  bool can_render() const { return opt.render && mj::renderer_available(); }
  Figure picture(std::string file, std::string caption, mj::RenderConfig config) {
    const auto t0 = Clock::now();
    const double cpu0 = process_cpu_seconds();
    if (!arm) arm = mj::load_arm(opt.model, ChainSpec{}, {mj::ModelUse::kPhysics});
    if (!renderer) renderer = std::make_unique<mj::Renderer>(arm->model.get(), arm->chain, kPictureWidth, kPictureHeight);
    config.width = kPictureWidth;
    config.height = kPictureHeight;
    Figure f;
    f.file = std::move(file);
    f.caption = std::move(caption);
    f.png = mj::encode_png(renderer->render(config));
    f.width = kPictureWidth;
    f.height = kPictureHeight;
    pictures.push_back(f.file);
    render_seconds += seconds_since(t0);
    render_cpu_seconds += process_cpu_seconds() - cpu0;
    return f;
  }

  // Runs one experiment: times it, stores its JSON, keeps its table (written into a buffer, the
  // same text the command prints).
  template <class F, class J, class P, class D>
  void step(Section s, F&& run, J&& to_json_fn, P&& print_fn, D&& describe) {
    const auto t0 = Clock::now();
    const auto result = progress->run(s.command, std::forward<F>(run));
    s.seconds = seconds_since(t0);
    experiments[s.command] = to_json_fn(result);
    timing[s.command] = std::round(s.seconds * 100) / 100;
    fmt::memory_buffer table;
    print_fn(result, table);
    s.terminal = fmt::to_string(table);
    describe(s, result);
    sections.push_back(std::move(s));
  }
  void missing(Section s) {
    s.available = false;
    sections.push_back(std::move(s));
  }
};

Section section(std::string command, std::string title, std::string explanation) {
  Section s;
  s.command = std::move(command);
  s.title = std::move(title);
  s.explanation = std::move(explanation);
  return s;
}

constexpr const char* kDifferentPoses =
    "our random poses are not the lesson's (armkin's own seeded generator, seed {}), and we link MuJoCo {} where "
    "the lesson used MuJoCo 3 from Python";

// ---- the experiments, in the lesson's order ---------------------------------------------------

// fk-diff twice: the offsets from the compiled model, and typed from the XML (the lesson's
// check-yourself question), which a model may refuse (e.g. an euler frame): then why.
struct FkPair {
  experiments::FkDiffResult compiled;
  std::optional<experiments::FkDiffResult> typed;
  std::string typed_error;
};

FkPair run_fk_pair(const experiments::FkDiffConfig& fk) {
  FkPair p{experiments::run_fk_diff(fk), std::nullopt, {}};
  experiments::FkDiffConfig typed = fk;
  typed.offsets_from = experiments::OffsetsFrom::kText;
  try {
    p.typed = experiments::run_fk_diff(typed);
  } catch (const InputError& e) {
    p.typed_error = e.what();
  }
  return p;
}

void run_fk(Run& run) {
  experiments::FkDiffConfig fk;
  fk.model = run.opt.model;
  fk.poses = run.n.fk_poses;
  fk.seed = run.opt.seed;
  run.step(
      section("fk-diff", "Our FK against MuJoCo's",
              "The same random joint angles go through armkin's forward kinematics and through mj_kinematics, "
              "and the tool-frame poses are subtracted. armkin's FK composes the same fixed offsets and hinge "
              "turns as rotation matrices about each joint's own axis, MuJoCo's as quaternions, so what is left "
              "is rounding in the last bits of a double; a real mistake (a transposed rotation, a wrong "
              "composition order) would show up as centimetres, and anything above 1e-12 m would count as one. "
              "armkin also keeps a second kernel that performs mj_kinematics' own operations in its order: "
              "that one agrees bit for bit."),
      [fk] { return run_fk_pair(fk); },
      [&run](const FkPair& p) {
        // The typed-offsets run is stored beside the section's own, under its own command.
        if (p.typed) run.experiments["fk-diff --offsets-from text"] = to_json(*p.typed);
        return to_json(p.compiled);
      },
      [](const FkPair& p, fmt::memory_buffer& out) { print_table(p.compiled, out, false); },
      [&run](Section& s, const FkPair& p) {
        const experiments::FkDiffResult& r = p.compiled;
        run.ladder.geometry = r.worst_position_m;
        s.rows.push_back(ours_only("random poses", std::to_string(r.run.count),
                                   fmt::format("{:g}", lesson_fig(LessonFigureId::kFkPoses).value)));
        // Both at rounding level (a few units of 1e-16) counts as agreement.
        Row pos = compare_to("worst tool-point gap", LessonFigureId::kFkWorstPosition, r.worst_position_m);
        pos.agree = r.worst_position_m <= 1e-15;
        s.rows.push_back(pos);
        s.rows.push_back(ours_only("worst rotation-matrix entry gap", sci(r.worst_rotation)));
        s.rows.push_back(ours_only("MuJoCo-order kernel, worst tool-point gap", sci(r.mujoco_kernel_worst_position_m)));
        // The lesson's check-yourself question: the numbers typed from the XML, not read from
        // the compiled model, must give the same answer (fk-diff --offsets-from text).
        const std::string typed_gap =
            p.typed ? sci(p.typed->worst_position_m) + " m" : std::string("not read: ") + p.typed_error;
        s.rows.push_back(ours_only("offsets typed from the XML", typed_gap, "the same answer"));
        s.rows.push_back({"a bug would exceed", "1e-12 m", "1e-12 m", false, true});
        s.why = fmt::format(
            "both gaps are rounding, but rounding depends on the exact poses and operation order; {}",
            fmt::format(kDifferentPoses, r.run.seed, r.mujoco_version));
      });

  experiments::BreakConfig br;
  br.model = run.opt.model;
  br.poses = run.n.break_poses;
  br.seed = run.opt.seed;
  run.step(
      section("break", "Breaking the chain on purpose",
              "To prove that the diff has teeth, two fixed link offsets of our chain are swapped and the tool point "
              "of the broken chain is compared with the intact one over random poses. A composition mistake moves "
              "the tip by tens of centimetres, so a passing diff can never be confused with a broken one."),
      [br] { return experiments::run_break(br); }, [](const auto& r) { return to_json(r); },
      [](const auto& r, fmt::memory_buffer& out) { print_table(r, out); },
      [&run](Section& s, const experiments::BreakResult& r) {
        run.ladder.broken = r.swap.median_m;
        s.rows.push_back(ours_only("offsets swapped", r.swap.name_i + " <-> " + r.swap.name_j, "two of six (unnamed)"));
        s.rows.push_back(compare_to("median tip move", LessonFigureId::kBreakMedian, r.swap.median_m,
                                    fmt::format("about {:g} m", lesson_fig(LessonFigureId::kBreakMedian).value),
                                    fmt::format("{:.3f} m", r.swap.median_m)));
        s.rows.push_back(compare_to("worst tip move", LessonFigureId::kBreakWorst, r.swap.worst_m,
                                    fmt::format("about {:g} m", lesson_fig(LessonFigureId::kBreakWorst).value),
                                    fmt::format("{:.3f} m", r.swap.worst_m)));
        s.why = "the lesson does not say which two offsets it swapped; we swap " + r.swap.name_i + " and " +
                r.swap.name_j + ", over our own random poses";
      });
}

std::string eps_figure(const experiments::EpsSweepResult& r) {
  svg::LineChart c;
  c.title = "The finite-difference valley";
  c.x = axis("step eps (rad)", true);
  c.y = axis("worst |J - mj_jacSite| over the poses (m/rad)", true);
  svg::Series fwd = series("forward difference"), cen = series("central difference"), cs = series("complex step"),
              les = series("lesson, forward", "#777777", true);
  for (const auto& row : r.rows) {
    fwd.x.push_back(row.eps), fwd.y.push_back(row.forward);
    cen.x.push_back(row.eps), cen.y.push_back(row.central);
    cs.x.push_back(row.eps), cs.y.push_back(row.complex_step);
  }
  for (const auto& f : experiments::lesson_forward_column()) les.x.push_back(f.at), les.y.push_back(f.value);
  c.series = {fwd, cen, cs, les};
  c.vlines = {{r.sqrt_machine_eps, "sqrt(machine eps)"}};
  return svg::line_chart(c);
}

void run_jacobians(Run& run) {
  experiments::EpsSweepConfig eps;
  eps.model = run.opt.model;
  eps.poses = run.n.eps_poses;
  eps.seed = run.opt.seed;
  run.step(
      section("eps-sweep", "The finite-difference valley",
              "A finite-difference Jacobian carries two errors: truncation, which shrinks with the step eps, and "
              "cancellation between two nearly equal FK results, which grows as eps shrinks. They cross near the "
              "square root of machine epsilon for the forward difference (about 1.5e-8) and near its cube root for "
              "the central one. The complex step subtracts nothing, so it stays at rounding level however small "
              "the step."),
      [eps] { return experiments::run_eps_sweep(eps); }, [](const auto& r) { return to_json(r); },
      [](const auto& r, fmt::memory_buffer& out) { print_table(r, out); },
      [&run](Section& s, const experiments::EpsSweepResult& r) {
        run.ladder.fd = r.forward.worst;
        for (const auto& row : r.rows) {
          for (const auto& f : experiments::lesson_forward_column())
            if (std::abs(f.at / row.eps - 1) < 1e-9)
              s.rows.push_back(compare(fmt::format("forward difference, eps {}", sci(f.at, 0)), f.value, row.forward,
                                       f.tolerance, sci(f.value, 1), sci(row.forward)));
        }
        const auto& valley = lesson_fig(LessonFigureId::kForwardValleyEps);  // within a factor of ten
        Row bottom{"forward valley bottom (eps)", sci(valley.value, 0), sci(r.forward.eps, 0), true,
                   std::abs(std::log10(r.forward.eps / valley.value)) <= std::log10(valley.tolerance) + 1e-9};
        s.rows.push_back(bottom);
        s.rows.push_back(ours_only("central valley bottom (eps, worst)",
                                   fmt::format("{}, {}", sci(r.central.eps, 0), sci(r.central.worst))));
        double cs_small = 0;
        for (const auto& row : r.rows)
          if (row.eps <= 1e-8 * (1 + 1e-9)) cs_small = std::max(cs_small, row.complex_step);
        s.rows.push_back(ours_only("complex step, worst for eps <= 1e-8", sci(cs_small)));
        s.rows.push_back(ours_only("sqrt / cbrt of machine eps",
                                   fmt::format("{} / {}", sci(r.sqrt_machine_eps), sci(r.cbrt_machine_eps))));
        s.why = "the round-off side of the valley depends on which poses are sampled and on the order of operations "
                "inside each FK; " +
                fmt::format(kDifferentPoses, r.run.seed, mj::version());
        s.figures.push_back(make_figure("eps-valley.svg",
                                        "Worst disagreement with mj_jacSite against the step, log-log; the dashed "
                                        "grey line is the lesson's forward column",
                                        eps_figure(r)));
      });

  experiments::JacobianDiffConfig jd;
  jd.model = run.opt.model;
  jd.poses = run.n.jac_poses;
  jd.seed = run.opt.seed;
  run.step(
      section("jacobian-diff", "The analytic Jacobian against mj_jacSite",
              "The lesson only had finite differences; armkin also builds the Jacobian analytically from the joint "
              "axes and anchors, and by the complex step through the same templated FK. Both are compared entry by "
              "entry with mj_jacSite after mj_kinematics and mj_comPos, and both agree to rounding."),
      [jd] { return experiments::run_jacobian_diff(jd); }, [](const auto& r) { return to_json(r); },
      [](const auto& r, fmt::memory_buffer& out) { print_table(r, out); },
      [](Section& s, const experiments::JacobianDiffResult& r) {
        s.rows.push_back(ours_only("analytic, position rows (m/rad)", sci(r.worst_position_jacobian),
                                   "- (not in the lesson)"));
        s.rows.push_back(ours_only("analytic, rotation rows (rad/rad)", sci(r.worst_rotation_jacobian),
                                   "- (not in the lesson)"));
        s.rows.push_back(ours_only("complex step, position rows (m/rad)", sci(r.worst_complex_step),
                                   "- (not in the lesson)"));
        s.rows.push_back(ours_only("finite differences, eps 1e-6 (m/rad)", "see eps-sweep", "about 2e-7"));
      });

  experiments::RankConfig rk;
  rk.model = run.opt.model;
  rk.poses = run.n.rank_poses;
  rk.seed = run.opt.seed;
  run.step(
      section("rank", "The rank of a five-joint arm",
              "Five joints can move the tool frame in at most five independent directions, so the 6 x 5 Jacobian "
              "of the SO-101 has rank five and one direction of tool motion is always out of reach; the position "
              "rows alone have rank three. The smallest singular value over random poses shows how near they come "
              "to a singularity."),
      [rk] { return experiments::run_rank(rk); }, [](const auto& r) { return to_json(r); },
      [](const auto& r, fmt::memory_buffer& out) { print_table(r, out); },
      [](Section& s, const experiments::RankResult& r) {
        s.rows.push_back(count_row("rank of the 6 x n Jacobian", static_cast<int>(lesson_fig(LessonFigureId::kRank).value),
                                   r.rank_full, 0));
        s.rows.push_back(ours_only("rank of the 3 x n position Jacobian", std::to_string(r.rank_position),
                                   "3 (implied)"));
        s.rows.push_back(ours_only("smallest singular value, median / min",
                                   fmt::format("{} / {}", sci(r.min_singular.median), sci(r.min_singular.min))));
        s.why = "the lesson's figure is for the SO-101; this model has " + std::to_string(r.dof) + " chain joints";
      });
}

// ---- the pictures of the arm -------------------------------------------------------------------

constexpr mj::Rgba kTargetRgba{0.95f, 0.1f, 0.1f, 1};

// "Reachable is not usable": the deepest target below the floor, the arm at its IK solution
// through the (translucent) floor.
void below_floor_picture(Run& run, Section& s, const experiments::IkBatchResult& r) {
  int k = -1;
  for (size_t i = 0; i < r.target.size() && i < r.q.size(); ++i)
    if (i < r.is_below_floor.size() && r.is_below_floor[i] && (k < 0 || r.target[i][2] < r.target[k][2]))
      k = static_cast<int>(i);
  if (k < 0) return;
  mj::RenderConfig c;
  c.q = r.q[k];
  c.within_limits = false;
  c.floor_alpha = 0.55f;
  c.markers.push_back({r.target[k], 0.008, kTargetRgba});
  const mj::Arm& arm = run.arm ? *run.arm : run.arm.emplace(mj::load_arm(run.opt.model, ChainSpec{}, {mj::ModelUse::kPhysics}));
  c.camera = mj::fit_camera(arm.model.get(), arm.chain, {c.q}, {r.target[k], Vec3{r.target[k][0], r.target[k][1], 0}});
  s.figures.push_back(run.picture(
      "usable-below-floor.png",
      fmt::format("Target {} lies {:.0f} mm below the floor (red): the IK solution reaches it, so it counts as "
                  "reachable, but the arm passes through the floor (drawn translucent) to get there; ik --usable "
                  "turns such a solution down",
                  k, -1e3 * r.target[k][2]),
      c));
}

// "Where the agreement stops": the worst floor-contact pose and the worst free-space pose, each
// with the commanded IK solution as the ghost and the arm after the physics solid.
void settle_pictures(Run& run, Section& s, const experiments::SettleResult& r) {
  using experiments::PoseGroup;
  auto worst = [&r](PoseGroup g) {
    int k = -1;
    for (size_t i = 0; i < r.poses.size(); ++i)
      if (r.poses[i].group == g && !r.poses[i].q_end.empty() && (k < 0 || r.poses[i].gap_m > r.poses[k].gap_m))
        k = static_cast<int>(i);
    return k;
  };
  const int contact = worst(PoseGroup::kFloor), free = worst(PoseGroup::kFree);
  const std::string contact_gap = contact >= 0 ? fmt::format("{:.1f} mm", 1e3 * r.poses[contact].gap_m) : "none";
  const std::string free_gap = free >= 0 ? fmt::format("{:.2f} mm", 1e3 * r.poses[free].gap_m) : "none";
  const mj::Arm& arm = run.arm ? *run.arm : run.arm.emplace(mj::load_arm(run.opt.model, ChainSpec{}, {mj::ModelUse::kPhysics}));
  auto config = [&](const experiments::PoseRecord& p) {
    mj::RenderConfig c;
    c.q = p.q_end;
    c.ghost = p.q_cmd;
    c.within_limits = false;  // contact may push a settled joint a hair past its limit
    c.floor_alpha = 0.6f;
    c.markers.push_back({p.target, 0.007, kTargetRgba});
    c.camera = mj::fit_camera(arm.model.get(), arm.chain, {p.q_end, p.q_cmd}, {p.target});
    return c;
  };
  if (contact >= 0)
    s.figures.push_back(run.picture(
        "settle-contact.png",
        fmt::format("The worst floor-contact pose (target {}): the commanded IK solution as the translucent ghost, "
                    "reaching into the floor; the arm after 2 s of physics solid, stopped by the floor {} from the "
                    "target (red). In free space the worst gap is {}",
                    contact, contact_gap, free_gap),
        config(r.poses[contact])));
  if (free >= 0)
    s.figures.push_back(run.picture(
        "settle-free.png",
        fmt::format("The worst free-space pose (target {}): ghost and solid arm coincide, {} apart at the tool "
                    "(the servo's sag under gravity), against {} in floor contact",
                    free, free_gap, contact_gap),
        config(r.poses[free])));
}

void run_ik(Run& run) {
  using armkin::IkMethod;
  using armkin::IkStatus;
  auto solved_iterations = [](const experiments::IkBatchResult& r) {
    std::vector<int> out;
    for (size_t k = 0; k < r.iterations.size() && k < r.status.size(); ++k)
      if (r.status[k] == IkStatus::kSolved) out.push_back(r.iterations[k]);
    return out;
  };
  // Shares of the lesson's 200 targets against ours (share_of); the count below the floor varies
  // by about +-6 between random draws of 200, hence its wider tolerance in the table.
  const std::string targets_why = fmt::format(
      "the targets are FK of our own random angles (seed {}), not the lesson's, so the counts vary by a few",
      run.opt.seed);

  experiments::IkBatchConfig ik;
  ik.model = run.opt.model;
  ik.targets = run.n.ik_targets;
  ik.seed = run.opt.seed;
  auto default_iterations = std::make_shared<std::vector<int>>();
  run.step(
      section("ik", "Inverse kinematics on a five-joint arm",
              "Targets are made by FK of random angles within the limits, so every one is reachable, and each is "
              "solved for position only. armkin's default solver (Levenberg-Marquardt with limit-aware steps and "
              "several seeds) solves all of them to 1e-9 m in a few iterations, where the lesson's damped least "
              "squares stops at its 0.1 mm tolerance; five joints for three coordinates leave the wrist free."),
      [ik] { return experiments::run_ik_batch(ik); }, [t = run.opt.timing](const auto& r) { return to_json(r, false, t); },
      [](const auto& r, fmt::memory_buffer& out) { print_table(r, out); },
      [&, default_iterations](Section& s, const experiments::IkBatchResult& r) {
        *default_iterations = solved_iterations(r);
        s.rows.push_back(ours_only("targets", std::to_string(r.run.count),
                                   fmt::format("{:g}", lesson_fig(LessonFigureId::kIkTargets).value)));
        s.rows.push_back(ours_only("tolerance", sci(r.tolerance_m, 0) + " m", "0.1 mm"));
        s.rows.push_back(share_of("targets solved", LessonFigureId::kIkSolved, LessonFigureId::kIkTargets, r.solved, r.run.count));
        s.rows.push_back(compare_to("median iterations", LessonFigureId::kIkMedianIterations, r.median_iterations,
                                    fmt::format("{:g}", lesson_fig(LessonFigureId::kIkMedianIterations).value),
                                    fmt::format("{:g}", r.median_iterations)));
        s.rows.push_back(compare_to("median residual", LessonFigureId::kIkMedianResidual, r.median_residual_m));
        s.rows.push_back(share_of("targets below the floor", LessonFigureId::kIkBelowFloor, LessonFigureId::kIkTargets, r.below_floor,
                                  r.run.count));
        s.why = "our default solver is not the lesson's: it converges quadratically and polishes to 1e-9 m, so it "
                "needs fewer iterations and leaves a far smaller residual (ik --method dls below is the lesson's "
                "solver); " + targets_why;
      });

  experiments::IkBatchConfig dls = ik;
  dls.method = IkMethod::kDls;
  run.step(
      section("ik --method dls", "The lesson's solver, damped least squares",
              "The lesson's update, J^T (J J^T + lambda^2 I)^-1 e with every step clipped into the joint limits and "
              "random restarts, run on the same targets. It reproduces the lesson's table: nearly every target "
              "solved to 0.1 mm in about fifteen iterations."),
      [dls] { return experiments::run_ik_batch(dls); }, [t = run.opt.timing](const auto& r) { return to_json(r, false, t); },
      [](const auto& r, fmt::memory_buffer& out) { print_table(r, out); },
      [&, default_iterations](Section& s, const experiments::IkBatchResult& r) {
        s.rows.push_back(ours_only("tolerance", sci(r.tolerance_m, 0) + " m", "0.1 mm"));
        s.rows.push_back(share_of("targets solved", LessonFigureId::kIkSolved, LessonFigureId::kIkTargets, r.solved, r.run.count));
        s.rows.push_back(compare_to("median iterations", LessonFigureId::kIkMedianIterations, r.median_iterations,
                                    fmt::format("{:g}", lesson_fig(LessonFigureId::kIkMedianIterations).value),
                                    fmt::format("{:g}", r.median_iterations)));
        s.rows.push_back(compare_to("median residual", LessonFigureId::kIkMedianResidual, r.median_residual_m));
        s.rows.push_back(share_of("targets below the floor", LessonFigureId::kIkBelowFloor, LessonFigureId::kIkTargets, r.below_floor,
                                  r.run.count));
        s.why = "the residual depends on where inside the 0.1 mm tolerance each run stops, and " + targets_why;
        svg::Histogram h;
        h.title = "IK iterations per solved target";
        h.x_title = "iterations (summed over restarts)";
        h.y_title = "targets";
        svg::HistSeries a, b;
        a.name = "armkin default";
        a.values = *default_iterations;
        a.color = "#0072B2";
        b.name = "dls (the lesson's)";
        b.values = solved_iterations(r);
        b.color = "#D55E00";
        h.series = {a, b};
        h.overflow_at = 40;  // the restarts of the damped solver make a long, thin tail
        s.figures.push_back(make_figure("ik-iterations.svg",
                                        "How many iterations each solved target took, armkin's default solver "
                                        "against the lesson's damped least squares, on the same targets",
                                        svg::histogram(h)));
      });

  experiments::IkBatchConfig us = ik;
  us.usable = true;
  run.step(
      section("ik --usable", "Reachable is not usable",
              "Joint limits say which configurations the mechanism can hold, not where it is sensible to be: about "
              "a quarter of the reachable targets lie below the floor. With --usable a solution is accepted only "
              "when MuJoCo's collision detection finds no arm geom in the floor, and the solver restarts until it "
              "finds one; a target under the floor has none."),
      [us] { return experiments::run_ik_batch(us); }, [t = run.opt.timing](const auto& r) { return to_json(r, false, t); },
      [](const auto& r, fmt::memory_buffer& out) { print_table(r, out); },
      [&](Section& s, const experiments::IkBatchResult& r) {
        s.rows.push_back(share_of("targets below the floor", LessonFigureId::kIkBelowFloor, LessonFigureId::kIkTargets, r.below_floor,
                                  r.run.count));
        s.rows.push_back(ours_only("targets with a usable solution", fmt::format("{} of {}", r.usable, r.run.count),
                                   fmt::format("at most {:g} (implied)",
                                               lesson_fig(LessonFigureId::kIkTargets).value -
                                                   lesson_fig(LessonFigureId::kIkBelowFloor).value)));
        s.rows.push_back(ours_only("solutions turned down by the floor check", std::to_string(r.rejected)));
        s.why = targets_why;
        if (run.can_render()) below_floor_picture(run, s, r);
      });

  experiments::WorkspaceConfig ws;
  ws.model = run.opt.model;
  ws.samples = run.n.workspace_samples;
  ws.voxel = run.n.workspace_voxel;
  ws.usable = true;
  ws.direction = true;  // the tool's z axis within 10 degrees of straight down: picking from a table
  ws.seed = run.opt.seed;
  ws.ik_targets = run.n.ik_targets;
  run.step(
      section("workspace", "Reachable is not usable, mapped",
              "The lesson's third check-yourself question: joint limits describe the mechanism alone, and any "
              "workspace you quote has to be intersected with the scene. Joint space is sampled within the "
              "limits and the tool point binned into voxels; a sample is usable when the tool is above the floor "
              "and no arm geom reaches below it (armkin's own FK of the geoms' frames). The IK targets above are "
              "plotted on the maps, red when below the floor."),
      [ws] { return experiments::run_workspace(ws); }, [t = run.opt.timing](const auto& r) { return to_json(r, t); },
      [t = run.opt.timing](const auto& r, fmt::memory_buffer& out) { print_table(r, out, t); },
      [&](Section& s, const experiments::WorkspaceResult& r) {
        s.rows.push_back(ours_only("joint-space samples", fmt::format("{}", r.samples)));
        s.rows.push_back(ours_only("reachable volume", fmt::format("{:.1f} L", r.reachable.all)));
        s.rows.push_back(ours_only("usable volume", fmt::format("{:.1f} L ({:.0f}% of reachable)", r.usable.all,
                                                              100 * r.usable_fraction())));
        s.rows.push_back(ours_only("pointing down within 10 deg", fmt::format("{:.2f} L", r.dexterous.all)));
        s.rows.push_back(ours_only("change from 1/2 to all samples",
                                   fmt::format("{:.1f}% / {:.1f}%", 100 * r.reachable.change(), 100 * r.usable.change())));
        s.why = fmt::format("the lesson draws no map; these are ours, on {:.0f} mm voxels", r.voxel * 1000);
        s.figures.push_back(make_figure("workspace-top.svg",
                                        "Top view: tool-point samples per cell (log scale), usable cells outlined, "
                                        "the base and the IK targets",
                                        workspace_svg_top(r)));
        s.figures.push_back(make_figure("workspace-side.svg",
                                        "Side view: the floor cuts the reachable volume; targets below it (red) "
                                        "have no usable solution",
                                        workspace_svg_side(r)));
      });
}

std::vector<double> group_gaps(const experiments::SettleResult& r, experiments::PoseGroup g) {
  std::vector<double> out;
  for (const auto& p : r.poses)
    if (p.group == g) out.push_back(p.gap_m);
  return out;
}

void run_physics(Run& run) {
  using experiments::PoseGroup;
  // The setting closest to the lesson (docs/physics.md, the solver-by-start table): the lesson's
  // DLS solutions, with the 2 s of physics starting at rest at each solution. `armkin settle`'s
  // default (home start, armkin's solver) is one flag away (docs/physics.md has both, per MuJoCo).
  experiments::SettleConfig st;
  st.model = run.opt.model;
  st.targets = run.n.settle_targets;
  st.seed = run.opt.seed;
  st.method = armkin::IkMethod::kDls;
  st.start = experiments::SettleStart::kSolution;
  const std::string settle_why =
      "we compare the setting closest to the lesson, which does not say where its 2 s start: the lesson's DLS "
      "solutions with the physics starting at rest at each solution (settle --method dls --start solution; from the "
      "home pose with armkin's default solver the floor gap more than doubles); our targets come from our own random "
      "angles (seed " + std::to_string(run.opt.seed) + "), we run MuJoCo " + mj::version() +
      " (the lesson ran MuJoCo 3), and the embedded model is mesh-free, which changes which poses touch the floor; we also count "
      "self-contact and unsettled poses apart, where the lesson has only two groups";
  auto free_gaps = std::make_shared<std::vector<double>>();
  auto floor_gaps = std::make_shared<std::vector<double>>();
  run.step(
      section("settle", "Where the agreement stops",
              "Each IK solution is written into the position servos' setpoints and two seconds of physics run. In "
              "free space a proportional servo has to keep a small error to hold the arm up against gravity, so "
              "the tip stops a fraction of a millimetre short; where the solution lies inside the floor, contact "
              "stops the arm tens of millimetres away. Gravity torque divided by kp, mapped through the Jacobian, "
              "predicts the free-space gap. The lesson does not say where its 2 s of physics start; the setting "
              "closest to its figures, compared here, commands its damped-least-squares solutions and starts each "
              "run at rest at the solution (from the home pose the arm meets the floor on its way down, and the "
              "floor gap more than doubles)."),
      [st] { return experiments::run_settle(st); }, [](const auto& r) { return to_json(r); },
      [](const auto& r, fmt::memory_buffer& out) { print_table(r, out); },
      [&, free_gaps, floor_gaps](Section& s, const experiments::SettleResult& r) {
        run.ladder.servo = r.free.median_gap_m;
        run.ladder.contact = r.contact.median_gap_m;
        *free_gaps = group_gaps(r, PoseGroup::kFree);
        *floor_gaps = group_gaps(r, PoseGroup::kFloor);
        // Pose counts scale with the number of targets: compare shares of the commanded poses.
        using Id = LessonFigureId;
        s.rows.push_back(share_of("free-space poses", Id::kFreePoses, Id::kSettleTrials, r.free.poses, r.solved));
        s.rows.push_back(compare_to("free space, median gap", Id::kFreeMedian, r.free.median_gap_m));
        s.rows.push_back(compare_to("free space, worst gap", Id::kFreeWorst, r.free.worst_gap_m));
        s.rows.push_back(share_of("floor-contact poses", Id::kFloorPoses, Id::kSettleTrials, r.contact.poses, r.solved));
        s.rows.push_back(compare_to("floor contact, median gap", Id::kFloorMedian, r.contact.median_gap_m));
        s.rows.push_back(compare_to("floor contact, worst gap", Id::kFloorWorst, r.contact.worst_gap_m));
        s.rows.push_back(ours_only("arm touching itself / unsettled",
                                   fmt::format("{} / {}", r.self_contact.poses, r.unsettled)));
        s.rows.push_back(ours_only("predicted / measured, free space (median)",
                                   fmt::format("{:.3f}", r.predicted_over_measured)));
        s.rows.push_back(ours_only("setting compared (the closest to the lesson)",
                                   fmt::format("--method {} --start {}, MuJoCo {}", armkin::to_string(r.method),
                                               experiments::to_string(r.start), mj::version()),
                                   "DLS, start not said"));
        s.why = settle_why;
        s.show_why = true;  // the setting compared is worth saying even when every row agrees
        if (run.can_render()) settle_pictures(run, s, r);
      });

  experiments::KpSweepConfig kp;
  kp.model = run.opt.model;
  kp.targets = run.n.sweep_targets;
  kp.seed = run.opt.seed;
  run.step(
      section("kp-sweep", "Raising the servo gain",
              "A stiffer servo needs a smaller angle error to produce the same holding torque, so the free-space gap "
              "falls roughly as 1/kp. The contact gap hardly moves: there the floor, not the gain, decides where "
              "the arm stops."),
      [kp] { return experiments::run_kp_sweep(kp); }, [](const auto& r) { return to_json(r); },
      [](const auto& r, fmt::memory_buffer& out) { print_table(r, out); },
      [&run](Section& s, const experiments::KpSweepResult& r) {
        const experiments::KpRow* base = nullptr;
        const experiments::KpRow* stiff = nullptr;
        for (const auto& row : r.rows) {
          if (std::abs(row.kp - 998.22) < 1e-6) base = &row;
          if (std::abs(row.kp - 4000) < 1e-6) stiff = &row;
        }
        if (base) {
          run.ladder.default_targets = r.run.count;
          run.ladder.default_free = base->free.median_gap_m;
          run.ladder.default_contact = base->contact.median_gap_m;
        }
        if (base && stiff) {
          const double f = stiff->free.median_gap_m / base->free.median_gap_m - 1;
          const double c = stiff->contact.median_gap_m / base->contact.median_gap_m - 1;
          s.rows.push_back({"free-space median, kp 998.22 to 4000", "shrinks",
                            fmt::format("{} to {} ({:+.0f} %)", metres(base->free.median_gap_m),
                                        metres(stiff->free.median_gap_m), 100 * f),
                            true, f <= -0.3});
          s.rows.push_back({"floor-contact median, kp 998.22 to 4000", "does not shrink",
                            fmt::format("{} to {} ({:+.0f} %)", metres(base->contact.median_gap_m),
                                        metres(stiff->contact.median_gap_m), 100 * c),
                            true, std::abs(c) < 0.25});
        }
        for (const auto& row : r.rows)
          if (row.free.poses == 0)
            s.rows.push_back(ours_only(fmt::format("kp {:g}", row.kp),
                                       fmt::format("no free-space pose settled ({} unsettled)", row.unsettled)));
        s.why = "the lesson reports only the direction of the change, for kp 4000 against the model's 998.22";
        svg::LineChart c;
        c.title = "Settle gap against servo gain";
        c.x = axis("servo gain kp (N m/rad)", true);
        c.y = axis("gap between target and settled tip (m)", true);
        svg::Series fm = series("free space, median", "#0072B2"), fw = series("free space, worst", "#0072B2", true),
                    cm = series("floor contact, median", "#D55E00"),
                    cw = series("floor contact, worst", "#D55E00", true);
        for (const auto& row : r.rows) {
          auto add = [&](svg::Series& se, double v) { se.x.push_back(row.kp), se.y.push_back(v); };
          add(fm, row.free.poses ? row.free.median_gap_m : NAN);
          add(fw, row.free.poses ? row.free.worst_gap_m : NAN);
          add(cm, row.contact.poses ? row.contact.median_gap_m : NAN);
          add(cw, row.contact.poses ? row.contact.worst_gap_m : NAN);
        }
        c.series = {fm, fw, cm, cw};
        c.vlines = {{998.22, "model's kp"}};
        s.figures.push_back(make_figure("kp-sweep.svg",
                                        "Free-space and floor-contact gaps, median and worst, against kp (log-log)",
                                        svg::line_chart(c)));
      });

  // Gravity compensation at settle's default setting (home start, armkin's solver, whose 1e-12 m
  // residual leaves the sag alone to remove; the dls solutions stop up to 0.1 mm from the target).
  experiments::SettleConfig gc = st;
  gc.gravity_comp = true;
  gc.method = armkin::IkMethod::kDefault;
  gc.start = experiments::SettleStart::kHome;
  run.step(
      section("settle --gravity-comp", "Gravity compensation",
              "Adding the gravity torque as a feed-forward removes the reason for the free-space error, so the "
              "free-space gap all but vanishes; what remains is bounded by the joints' friction loss divided by "
              "kp. In contact the servo still pushes towards a pose inside the floor, so the contact gap stays."),
      [gc] { return experiments::run_settle(gc); }, [](const auto& r) { return to_json(r); },
      [](const auto& r, fmt::memory_buffer& out) { print_table(r, out); },
      [&run, free_gaps, floor_gaps](Section& s, const experiments::SettleResult& r) {
        // "was": the same setting without the feed-forward (the kp sweep's row at the model's kp),
        // when it ran on the same targets.
        const bool same = run.ladder.default_targets == r.run.count;
        auto was = [same](double v) { return same && std::isfinite(v) ? " (was " + metres(v) + ")" : std::string(); };
        s.rows.push_back(ours_only("free space, median gap", metres(r.free.median_gap_m) + was(run.ladder.default_free)));
        s.rows.push_back(
            ours_only("floor contact, median gap", metres(r.contact.median_gap_m) + was(run.ladder.default_contact)));
        s.rows.push_back(ours_only("friction-loss band, median", metres(r.friction_band_median_m)));
        svg::StripChart c;
        c.title = "Settle gaps: free space against floor contact";
        c.y = axis("gap between target and settled tip (m)", true);
        c.x_title = "pose group, after 2 s of physics";
        auto free_gc = group_gaps(r, experiments::PoseGroup::kFree);
        auto floor_gc = group_gaps(r, experiments::PoseGroup::kFloor);
        c.groups = {group("free (dls, at solution)", *free_gaps, "#0072B2"),
                    group("floor (dls, at solution)", *floor_gaps, "#D55E00"),
                    group("free, gravity comp.", free_gc, "#56B4E9"),
                    group("floor, gravity comp.", floor_gc, "#E69F00")};
        s.figures.push_back(make_figure("settle-gaps.svg",
                                        "Gap per pose on a log scale, with the quartiles and the median beside each "
                                        "group; without and with gravity compensation",
                                        svg::strip_chart(c)));
      });
}

// ---- the ladder -------------------------------------------------------------------------------

void build_ladder(const LadderFigures& l, lesson::Report& report) {
  // Each rung names its figure in the lesson's table (value, unit and agreement factor come from
  // there) and prints it as the lesson's own ladder does.
  struct Rung {
    const char* name;
    LessonFigureId id;
    double ours;
    std::string lesson_text;
  };
  using Id = LessonFigureId;
  const auto v = [](Id id) { return lesson_fig(id).value; };
  const Rung rungs[] = {
      {"geometry: our FK against MuJoCo's (worst)", Id::kFkWorstPosition, l.geometry,
       fmt::format("{:g} m", v(Id::kFkWorstPosition))},
      {"finite-difference Jacobian, best step (worst)", Id::kForward1e8, l.fd, sci(v(Id::kForward1e8), 1) + " m/rad"},
      {"servo settling in free space (median)", Id::kFreeMedian, l.servo, fmt::format("{:g} mm", 1e3 * v(Id::kFreeMedian))},
      // The lesson's own ladder rounds this one to whole millimetres.
      {"the arm pressed into the floor (median)", Id::kFloorMedian, l.contact,
       fmt::format("{:.0f} mm", 1e3 * v(Id::kFloorMedian))},
      {"for scale: a swapped link offset (break, median)", Id::kBreakMedian, l.broken,
       fmt::format("about {:g} m", v(Id::kBreakMedian))},
  };
  svg::BarChart c;
  c.title = "The error ladder: ours beside the lesson's";
  c.value = axis("gap (m; m/rad for the Jacobian)", true, 1e-17, 1);
  c.width = 900;
  svg::BarSeries lesson_bars{"lesson", {}, "#9aa4ad"}, ours{"armkin", {}, "#0072B2"};
  std::vector<std::string> lesson_labels, our_labels;
  for (const auto& r : rungs) {
    c.categories.push_back(r.name);
    const auto& fig = lesson_fig(r.id);
    lesson_bars.values.push_back(fig.value);
    ours.values.push_back(r.ours);
    lesson_labels.push_back(r.lesson_text);
    const bool per_rad = std::string(fig.unit) == "m/rad";
    const bool broken = r.id == LessonFigureId::kBreakMedian;
    const std::string text = !std::isfinite(r.ours) ? ""
                             : per_rad             ? sci(r.ours) + " m/rad"
                             : broken              ? fmt::format("{:.3f} m", r.ours)
                                                   : metres(r.ours);
    our_labels.push_back(text);
    report.ladder.push_back(std::isfinite(r.ours) ? compare(r.name, fig.value, r.ours, fig.tolerance, r.lesson_text, text)
                                                  : ours_only(r.name, "not measured in this build", r.lesson_text));
  }
  report.ladder[0].agree = l.geometry <= 1e-15;  // rounding against rounding
  c.series = {lesson_bars, ours};
  c.bar_labels = {lesson_labels, our_labels};
  report.overview.push_back(make_figure("ladder.svg",
                                        "Each kind of error on one log scale, from rounding in the geometry to "
                                        "contact; grey bars are the lesson's figures, blue ours",
                                        svg::bar_chart(c)));
}

// ---- output -----------------------------------------------------------------------------------

void print_section(const Section& s, int k, int n) {
  fmt::print("\n== {}/{}  armkin {}  ({:.1f} s) {}\n", k, n, s.command, s.seconds,
             std::string(std::max<int>(0, 60 - static_cast<int>(s.command.size())), '='));
  if (!s.available) {
    fmt::print("  not in this build of armkin\n");
    return;
  }
  fmt::print("{}", s.terminal);
  fmt::print("\n  {:<46} {:>22}  {:<24}\n", "lesson against ours", "lesson", "ours");
  for (const auto& r : s.rows)
    fmt::print("  {:<46} {:>22}  {:<24} {}\n", r.quantity, r.lesson, r.ours,
               r.compared ? (r.agree ? "agrees" : "DIFFERS") : "");
  if (s.why_shown()) fmt::print("  why: {}\n", s.why);
}

// ---- writing the report ---------------------------------------------------------------------
// Each file is written under a temporary name in DIR and renamed into place, results.json last
// (and an older results.json removed first), so that a run stopped at any point never leaves a
// report that looks complete. SIGINT and SIGTERM say so on stderr, remove the temporary file
// being written, and end the process as the signal would.

// What the signal handler needs, as plain C strings (it may only make async-signal-safe calls).
char g_interrupt_message[4096] = "";
char g_partial_file[4096] = "";

void on_interrupt(int sig) {
  if (g_partial_file[0]) unlink(g_partial_file);
  const ssize_t ignored = write(STDERR_FILENO, g_interrupt_message, std::strlen(g_interrupt_message));
  (void)ignored;
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void install_interrupt_handler(const fs::path& dir) {
  std::snprintf(g_interrupt_message, sizeof g_interrupt_message,
                "armkin: interrupted: the report in %s was not written (no results.json)\n", dir.c_str());
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

void write_file(const fs::path& p, const std::string& text) {
  const fs::path tmp = p.parent_path() / ("." + p.filename().string() + ".tmp-" + std::to_string(getpid()));
  std::snprintf(g_partial_file, sizeof g_partial_file, "%s", tmp.c_str());
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    f.close();
    if (!f) {
      std::error_code ec;
      fs::remove(tmp, ec);
      g_partial_file[0] = 0;
      throw InputError("--out: cannot write " + p.string());
    }
  }
  std::error_code ec;
  fs::rename(tmp, p, ec);
  g_partial_file[0] = 0;
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError("--out: cannot write " + p.string() + ": " + ec.message());
  }
}

// Creates the output directory up front, so that a bad --out fails before a minute of physics.
fs::path prepare_out(const std::string& out) {
  if (out.empty()) throw InputError("--out needs a directory name");
  const fs::path dir(out);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError("--out '" + out + "' is an existing file; give a directory (it is created if missing)");
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw InputError("--out '" + out + "' cannot be created: " + ec.message());
  const fs::path probe = dir / ".armkin-write-test";
  {
    std::ofstream f(probe);
    if (!f) throw InputError("--out '" + out + "' is not writable");
  }
  fs::remove(probe, ec);
  return dir;
}

int run_lesson(const Options& opt) {
  check_model(opt.model, mj::ModelUse::kPhysics);  // the lesson runs settle: refuse before any output
  const fs::path dir = prepare_out(opt.out);
  install_interrupt_handler(dir);
  {
    std::error_code ec;
    fs::remove(dir / "results.json", ec);  // an older run's would make a partial report look whole
  }
  const auto t0 = Clock::now();
  const int total = 12;
  Progress progress(total, isatty(STDERR_FILENO) != 0);
  Run run;
  run.opt = opt;
  run.n = counts_for(opt.quick);
  run.progress = &progress;

  lesson::Report report;
  report.model = opt.model.empty() ? mj::default_model_path() : opt.model;
  report.mujoco_version = mj::version();
  report.seed = opt.seed;
  report.quick = opt.quick;

  run_fk(run);
  run_jacobians(run);
  run_ik(run);
  run_physics(run);
  build_ladder(run.ladder, report);
  report.total_seconds = seconds_since(t0);
  report.sections = std::move(run.sections);

  nlohmann::json results{{"command", "lesson"},
                         {"seed", opt.seed},
                         {"model", report.model},
                         {"mujoco_version", report.mujoco_version},
                         {"quick", opt.quick},
                         {"experiments", run.experiments}};
  results["pictures"] = run.pictures;
  if (!opt.render)
    results["pictures_note"] = "left out (--no-render)";
  else if (!mj::renderer_available())
    results["pictures_note"] = mj::renderer_missing();
  if (opt.timing) {
    results["seconds"] = run.timing;
    results["total_seconds"] = std::round(report.total_seconds * 100) / 100;
    results["render_seconds"] = std::round(run.render_seconds * 100) / 100;
    results["cpu_seconds"] = std::round(process_cpu_seconds() * 100) / 100;
    results["render_cpu_seconds"] = std::round(run.render_cpu_seconds * 100) / 100;
  }
  nlohmann::json missing = nlohmann::json::array();
  for (const auto& s : report.sections)
    if (!s.available) missing.push_back(s.command);
  results["not_in_this_build"] = missing;
  nlohmann::json ladder = nlohmann::json::array();
  for (const auto& r : report.ladder) ladder.push_back({{"rung", r.quantity}, {"lesson", r.lesson}, {"ours", r.ours}});
  results["ladder"] = ladder;

  for (const auto& f : report.overview) write_file(dir / f.file, svg::as_file(f.svg));
  for (const auto& s : report.sections)
    for (const auto& f : s.figures) write_file(dir / f.file, f.is_picture() ? f.png : svg::as_file(f.svg));
  write_file(dir / "report.html", lesson::render_html(report));
  write_file(dir / "report.md", lesson::render_markdown(report));
  write_file(dir / "results.json", results.dump(2) + "\n");
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  if (opt.json) {
    print_json(results);
    return 0;
  }
  fmt::print("armkin lesson: every experiment of \"Your kinematics meets theirs\", the lesson's figures beside ours\n");
  fmt::print("  MuJoCo {}, model {}, seed {}{}\n", report.mujoco_version, report.model, opt.seed,
             opt.quick ? ", --quick" : "");
  int k = 0;
  for (const auto& s : report.sections) print_section(s, ++k, static_cast<int>(report.sections.size()));
  fmt::print("\n== the error ladder {}\n", std::string(50, '='));
  for (const auto& r : report.ladder)
    fmt::print("  {:<52} {:>16}  {:<14} {}\n", r.quantity, r.lesson, r.ours,
               r.compared ? (r.agree ? "agrees" : "differs") : "");
  fmt::print("\n  wrote {}/results.json, report.html, report.md, the SVG figures and {} pictures ({:.1f} s in all, "
             "{:.1f} s of it drawing the pictures)\n",
             dir.string(), run.pictures.size(), report.total_seconds, run.render_seconds);
  return 0;
}

}  // namespace

void add_lesson_command(Registry& reg) {
  auto* sub = reg.app->add_subcommand("lesson", "every experiment of the lesson, with a report directory");
  auto opt = std::make_shared<Options>();
  sub->add_option("--out", opt->out, "report directory (created if missing)")->capture_default_str();
  sub->add_option("--model", opt->model, kModelHelp)->check(not_empty("a file"));
  add_seed_option(sub, opt->seed);
  sub->add_flag("--quick", opt->quick, "small counts, so that the run takes a few seconds (for tests)");
  sub->add_flag("--json", opt->json, "print results.json on stdout instead of the tables");
  sub->add_flag("--timing", opt->timing, "add wall-clock seconds to results.json (they differ from run to run)");
  sub->add_flag("--no-render", [opt](int64_t) { opt->render = false; },
                "leave out the pictures of the arm (MuJoCo's renderer), e.g. to measure what they cost");
  reg.on_run(sub, [opt] { return run_lesson(*opt); });
}

}  // namespace armkin::cli
