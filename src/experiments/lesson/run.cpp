#include "armkin/experiments/lesson/lesson.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <limits>
#include <stdexcept>
#include <thread>

#include "armkin/batch.hpp"
#include "armkin/error.hpp"
#include "armkin/text.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/mujoco/model.hpp"

// ---- the lesson, run ------------------------------------------------------------------------

namespace armkin::experiments {

namespace {

using Id = LessonFigureId;
using Clock = std::chrono::steady_clock;

std::string sci(double v, int digits = 2) { return format_sci(v, digits); }
std::string num(double v) { return format_g(v); }

double fig(Id id) { return lesson_figure(id).value; }

LessonSection section(std::string id, std::string command, std::string title, std::string explanation) {
  LessonSection s;
  s.id = std::move(id);
  s.command = std::move(command);
  s.title = std::move(title);
  s.explanation = std::move(explanation);
  return s;
}

std::string different_poses(uint64_t seed, const std::string& version) {
  return "our random poses are not the lesson's (armkin's own seeded generator, seed " + std::to_string(seed) +
         "), and we link MuJoCo " + version + " where the lesson used MuJoCo 3 from Python";
}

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

// An experiment's config with the lesson's model and seed, and its count.
template <class C, class N, class M>
C config_for(const LessonConfig& c, N C::*count_field, M count) {
  C out;
  out.model = c.model;
  out.*count_field = static_cast<N>(count);
  out.seed = c.seed;
  return out;
}

constexpr int kSteps = kLessonSteps;

// Runs one experiment: says so, times it, and keeps its section.
class Steps {
 public:
  Steps(const LessonConfig& c, LessonResult& out) : config_(c), out_(out) {}
  template <class F, class D>
  void step(LessonSection s, F&& run, D&& describe) {
    if (config_.on_step) config_.on_step(++done_, kSteps, s.command);
    const auto t0 = Clock::now();
    run();
    s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    describe(s);
    out_.sections.push_back(std::move(s));
  }

  // A step that is no section (the seeds' runs): said, not kept.
  void note(const std::string& what) {
    if (config_.on_step) config_.on_step(++done_, kSteps, what);
  }

 private:
  const LessonConfig& config_;
  LessonResult& out_;
  int done_ = 0;
};

// ---- the experiments, in the lesson's order ---------------------------------------------------

void run_fk(const LessonConfig& config, const Counts& n, Steps& steps, LessonResult& out) {
  auto fk = config_for(config, &FkDiffConfig::poses, n.fk_poses);
  steps.step(
      section("fk_diff", "fk-diff", "Our FK against MuJoCo's",
              "The same random joint angles go through armkin's forward kinematics and through mj_kinematics, "
              "and the tool-frame poses are subtracted. armkin's FK composes the same fixed offsets and hinge "
              "turns as rotation matrices about each joint's own axis, MuJoCo's as quaternions, so what is left "
              "is rounding in the last bits of a double; a real mistake (a transposed rotation, a wrong "
              "composition order) would show up as centimetres, and anything above 1e-12 m would count as one. "
              "armkin also keeps a second kernel that performs mj_kinematics' own operations in its order: "
              "that one agrees bit for bit."),
      [&] {
        // Twice: the offsets from the compiled model, and typed from the XML (the lesson's
        // check-yourself question), which a model may refuse (e.g. an euler frame): then why.
        out.fk = run_fk_diff(fk);
        FkDiffConfig typed = fk;
        typed.offsets_from = OffsetsFrom::kText;
        try {
          out.fk_typed = run_fk_diff(typed);
        } catch (const InputError& e) {
          out.fk_typed_error = e.what();
        }
      },
      [&](LessonSection& s) {
        const FkDiffResult& r = out.fk;
        s.rows.push_back(ours_only("random poses", std::to_string(r.run.count), num(fig(Id::kFkPoses))));
        s.rows.push_back(rounding_to("worst tool-point gap", Id::kFkWorstPosition, r.worst_position_m));
        s.rows.push_back(ours_only("worst rotation-matrix entry gap", sci(r.worst_rotation)));
        s.rows.push_back(ours_only("MuJoCo-order kernel, worst tool-point gap", sci(r.mujoco_kernel_worst_position_m)));
        // The numbers typed from the XML, not read from the compiled model, must give the same
        // answer (fk-diff --offsets-from text).
        const std::string typed_gap = out.fk_typed ? sci(out.fk_typed->worst_position_m) + " m"
                                                   : std::string("not read: ") + out.fk_typed_error;
        s.rows.push_back(ours_only("offsets typed from the XML", typed_gap, "the same answer"));
        s.rows.push_back({"a bug would exceed", "1e-12 m", "1e-12 m", false, true});
        s.why = "both gaps are rounding, but rounding depends on the exact poses and operation order; " +
                different_poses(r.run.seed, r.mujoco_version);
      });

  auto br = config_for(config, &BreakConfig::poses, n.break_poses);
  steps.step(
      section("break", "break", "Breaking the chain on purpose",
              "To prove that the diff has teeth, two fixed link offsets of our chain are swapped and the tool point "
              "of the broken chain is compared with the intact one over random poses. A composition mistake moves "
              "the tip by tens of centimetres, so a passing diff can never be confused with a broken one."),
      [&] { out.broken = run_break(br); },
      [&](LessonSection& s) {
        const BreakResult& r = out.broken;
        s.rows.push_back(ours_only("offsets swapped", r.swap.name_i + " <-> " + r.swap.name_j, "two of six (unnamed)"));
        s.rows.push_back(compare_to("median tip move", Id::kBreakMedian, r.swap.median_m,
                                    "about " + num(fig(Id::kBreakMedian)) + " m", format_number("%.3f m", r.swap.median_m)));
        s.rows.push_back(compare_to("worst tip move", Id::kBreakWorst, r.swap.worst_m,
                                    "about " + num(fig(Id::kBreakWorst)) + " m", format_number("%.3f m", r.swap.worst_m)));
        s.why = "the lesson does not say which two offsets it swapped; we swap " + r.swap.name_i + " and " +
                r.swap.name_j + ", over our own random poses";
      });
}

void run_jacobians(const LessonConfig& config, const Counts& n, Steps& steps, LessonResult& out) {
  auto eps = config_for(config, &EpsSweepConfig::poses, n.eps_poses);
  steps.step(
      section("eps_sweep", "eps-sweep", "The finite-difference valley",
              "A finite-difference Jacobian carries two errors: truncation, which shrinks with the step eps, and "
              "cancellation between two nearly equal FK results, which grows as eps shrinks. They cross near the "
              "square root of machine epsilon for the forward difference (about 1.5e-8) and near its cube root for "
              "the central one. The complex step subtracts nothing, so it stays at rounding level however small "
              "the step."),
      [&] { out.eps = run_eps_sweep(eps); },
      [&](LessonSection& s) {
        const EpsSweepResult& r = out.eps;
        for (const auto& row : r.rows) {
          for (const auto& f : lesson_forward_column())
            if (std::abs(f.at / row.eps - 1) < 1e-9)
              s.rows.push_back(compare("forward difference, eps " + sci(f.at, 0), f.value, row.forward, f.tolerance,
                                       sci(f.value, 1), sci(row.forward)));
        }
        const auto& valley = lesson_figure(Id::kForwardValleyEps);  // within a factor of ten
        s.rows.push_back({"forward valley bottom (eps)", sci(valley.value, 0), sci(r.forward.eps, 0), true,
                          std::abs(std::log10(r.forward.eps / valley.value)) <= std::log10(valley.tolerance) + 1e-9,
                          LessonRule::kDecade, valley.value, r.forward.eps, valley.tolerance});
        s.rows.push_back(ours_only("central valley bottom (eps, worst)",
                                   sci(r.central.eps, 0) + ", " + sci(r.central.worst)));
        double cs_small = 0;
        for (const auto& row : r.rows)
          if (row.eps <= 1e-8 * (1 + 1e-9)) cs_small = std::max(cs_small, row.complex_step);
        s.rows.push_back(ours_only("complex step, worst for eps <= 1e-8", sci(cs_small)));
        s.rows.push_back(ours_only("sqrt / cbrt of machine eps", sci(r.sqrt_machine_eps) + " / " + sci(r.cbrt_machine_eps)));
        s.why = "the round-off side of the valley depends on which poses are sampled and on the order of operations "
                "inside each FK; " +
                different_poses(r.run.seed, mj::version());
      });

  auto jd = config_for(config, &JacobianDiffConfig::poses, n.jac_poses);
  steps.step(
      section("jacobian_diff", "jacobian-diff", "The analytic Jacobian against mj_jacSite",
              "The lesson only had finite differences; armkin also builds the Jacobian analytically from the joint "
              "axes and anchors, and by the complex step through the same templated FK. Both are compared entry by "
              "entry with mj_jacSite after mj_kinematics and mj_comPos, and both agree to rounding."),
      [&] { out.jacobian = run_jacobian_diff(jd); },
      [&](LessonSection& s) {
        const JacobianDiffResult& r = out.jacobian;
        s.rows.push_back(ours_only("analytic, position rows (m/rad)", sci(r.worst_position_jacobian), "- (not in the lesson)"));
        s.rows.push_back(ours_only("analytic, rotation rows (rad/rad)", sci(r.worst_rotation_jacobian), "- (not in the lesson)"));
        s.rows.push_back(ours_only("complex step, position rows (m/rad)", sci(r.worst_complex_step), "- (not in the lesson)"));
        s.rows.push_back(ours_only("finite differences, eps 1e-6 (m/rad)", "see eps-sweep", "about 2e-7"));
      });

  auto rk = config_for(config, &RankConfig::poses, n.rank_poses);
  steps.step(
      section("rank", "rank", "The rank of a five-joint arm",
              "Five joints can move the tool frame in at most five independent directions, so the 6 x 5 Jacobian "
              "of the SO-101 has rank five and one direction of tool motion is always out of reach; the position "
              "rows alone have rank three. The smallest singular value over random poses shows how near they come "
              "to a singularity."),
      [&] { out.rank = run_rank(rk); },
      [&](LessonSection& s) {
        const RankResult& r = out.rank;
        s.rows.push_back(count_row("rank of the 6 x n Jacobian", static_cast<int>(fig(Id::kRank)), r.rank_full, 0));
        s.rows.push_back(ours_only("rank of the 3 x n position Jacobian", std::to_string(r.rank_position), "3 (implied)"));
        s.rows.push_back(ours_only("smallest singular value, median / min",
                                   sci(r.min_singular.median) + " / " + sci(r.min_singular.min)));
        s.why = "the lesson's figure is for the SO-101; this model has " + std::to_string(r.dof) + " chain joints";
      });
}

// ---- the seeds: every draw-dependent run, once per seed, on the pool ---------------------------

// The physics setting every section that commands solutions compares (docs/physics.md, the
// solver-by-start table): the lesson's DLS solutions, the 2 s of physics starting at rest at each
// solution. `armkin settle`'s default (home start, armkin's solver) gives the extra rows.
constexpr IkMethod kCompared = IkMethod::kDls;
constexpr SettleStart kComparedStart = SettleStart::kSolution;
// The damping of the row beside the dls preset's: a fifth of it.
constexpr double kLowLambda = 0.01;

struct SeedRun {
  IkBatchResult ik, dls, dls_low, usable;
  SettleResult settle;
  std::vector<SettleResult> kp;  // kDefaultKpList's gains (the first physics_seeds seeds only)
  std::optional<SettleResult> gc;
};

struct SeedRuns {
  std::vector<SeedRun> runs;  // seed, seed + 1, ...
  SettleResult settle_home, gc_home;  // --seed only: armkin's default solver from home (extra rows)
};

enum class Job { kIk, kSettle, kKp, kGc, kSettleHome, kGcHome };
struct Item {
  Job job;
  int seed;    // index into the seeds
  int kp = 0;  // index into kDefaultKpList
};

struct PoolContext {
  const LessonConfig* config;
  const Counts* n;
  const std::vector<Item>* items;
  SeedRuns* out;
  std::vector<std::exception_ptr>* errors;
};

SettleConfig settle_config(const LessonConfig& c, const Counts& n, uint64_t seed) {
  SettleConfig s;
  s.model = c.model;
  s.targets = n.settle_targets;
  s.seed = seed;
  s.method = kCompared;
  s.start = kComparedStart;
  return s;
}

void run_item(const PoolContext& c, const Item& it) {
  const LessonConfig& config = *c.config;
  const Counts& n = *c.n;
  const uint64_t seed = config.seed + static_cast<uint64_t>(it.seed);
  SeedRun& run = c.out->runs[it.seed];
  switch (it.job) {
    case Job::kIk: {
      IkBatchConfig ik;
      ik.model = config.model;
      ik.targets = n.ik_targets;
      ik.seed = seed;
      run.ik = run_ik_batch(ik);
      ik.method = IkMethod::kDls;
      run.dls = run_ik_batch(ik);
      ik.lambda = kLowLambda;
      run.dls_low = run_ik_batch(ik);
      ik.lambda.reset();
      ik.method = IkMethod::kDefault;
      ik.usable = true;
      run.usable = run_ik_batch(ik);
      break;
    }
    case Job::kSettle: run.settle = run_settle(settle_config(config, n, seed)); break;
    case Job::kKp: {
      SettleConfig s = settle_config(config, n, seed);
      s.targets = n.sweep_targets;
      s.kp = kDefaultKpList[it.kp];
      run.kp[it.kp] = run_settle(s);
      break;
    }
    case Job::kGc: {
      SettleConfig s = settle_config(config, n, seed);
      s.gravity_comp = true;
      run.gc = run_settle(s);
      break;
    }
    case Job::kSettleHome:
    case Job::kGcHome: {
      SettleConfig s = settle_config(config, n, seed);
      s.method = IkMethod::kDefault;
      s.start = SettleStart::kHome;
      s.gravity_comp = it.job == Job::kGcHome;
      (it.job == Job::kGcHome ? c.out->gc_home : c.out->settle_home) = run_settle(s);
      break;
    }
  }
}

void pool_job(const void* context, BatchWorkspace::Slot&, int begin, int end) {
  const auto& c = *static_cast<const PoolContext*>(context);
  for (int i = begin; i < end; ++i) {
    try {
      run_item(c, (*c.items)[i]);
    } catch (...) {
      (*c.errors)[i] = std::current_exception();
    }
  }
}

// Every seed's runs, the costliest items first so that the threads finish together. Each item
// depends only on its seed and its setting, so the results do not depend on the thread count.
SeedRuns run_seeds(const LessonConfig& config, const Counts& n, int seeds, int physics_seeds) {
  SeedRuns out;
  out.runs.resize(seeds);
  std::vector<Item> items;
  for (int s = 0; s < physics_seeds; ++s) {
    out.runs[s].kp.resize(kDefaultKpList.size());
    for (int k = 0; k < static_cast<int>(kDefaultKpList.size()); ++k) items.push_back({Job::kKp, s, k});
  }
  for (int s = 0; s < seeds; ++s) items.push_back({Job::kSettle, s});
  for (int s = 0; s < physics_seeds; ++s) items.push_back({Job::kGc, s});
  items.push_back({Job::kSettleHome, 0});
  items.push_back({Job::kGcHome, 0});
  for (int s = 0; s < seeds; ++s) items.push_back({Job::kIk, s});
  std::vector<std::exception_ptr> errors(items.size());
  const mj::Arm arm = mj::load_arm(config.model, ChainSpec{});
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, kMaxBatchThreads);
  BatchWorkspace pool(arm.chain, threads, 0);
  const PoolContext context{&config, &n, &items, &out, &errors};
  pool.run(pool_job, &context, static_cast<int>(items.size()), 1);
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

// Ours for every seed, --seed first.
template <class F>
std::vector<double> per_seed(const SeedRuns& s, int count, F&& f) {
  std::vector<double> v;
  for (int i = 0; i < count; ++i) v.push_back(f(s.runs[i]));
  return v;
}
double share(int part, int whole) { return whole > 0 ? static_cast<double>(part) / whole : NAN; }
// The lesson's share of its figure: 145 of 198.
double lesson_share(Id id, Id of) { return fig(id) / fig(of); }

// The steps of ik_rows and the settle rows: a figure (or a share) of ours against the lesson's,
// with our spread.
LessonRow spread_share(std::string quantity, Id id, Id of, int ours, int ours_of, const std::vector<double>& shares) {
  const double l = lesson_share(id, of);
  return with_spread(share_of(std::move(quantity), id, of, ours, ours_of), l, l, shares, "share");
}
LessonRow spread_figure(LessonRow row, Id id, const std::vector<double>& values, const char* unit = "m") {
  const double l = fig(id);
  return with_spread(std::move(row), l, l, values, unit);
}

LessonSetting ik_setting(IkMethod method, int seeds) {
  LessonSetting s;
  s.method = armkin::to_string(method);
  s.seeds = seeds;
  return s;
}
LessonSetting physics_setting(const SettleResult& r, int seeds) {
  LessonSetting s;
  s.method = armkin::to_string(r.method);
  s.start = to_string(r.start);
  s.kp = r.kp;
  s.gravity_comp = r.gravity_comp;
  s.seeds = seeds;
  return s;
}

void run_ik(const LessonConfig& config, const Counts& n, Steps& steps, LessonResult& out, const SeedRuns& seeds) {
  const int N = out.seeds;
  const std::string targets_why = "the targets are FK of our own random angles (seeds " + std::to_string(config.seed) +
                                  " and on), not the lesson's, so the counts vary from draw to draw";
  using R = const SeedRun&;
  // The rows of one solver's batch over the seeds; get picks the batch from a seed's runs.
  auto ik_rows = [&](LessonSection& s, const IkBatchResult& r, auto get, const std::string& prefix, bool design,
                     const std::string& design_why) {
    auto solved = per_seed(seeds, N, [&](R x) { return share(get(x).solved, get(x).run.count); });
    auto its = per_seed(seeds, N, [&](R x) { return get(x).median_iterations; });
    auto res = per_seed(seeds, N, [&](R x) { return get(x).median_residual_m; });
    LessonRow sv = spread_share(prefix + "targets solved", Id::kIkSolved, Id::kIkTargets, r.solved, r.run.count, solved);
    s.rows.push_back(design ? by_design(sv, design_why) : sv);
    LessonRow it = spread_figure(compare_to(prefix + "median iterations", Id::kIkMedianIterations, r.median_iterations,
                                            num(fig(Id::kIkMedianIterations)), num(r.median_iterations)),
                                 Id::kIkMedianIterations, its, "iterations");
    LessonRow rs = spread_figure(compare_to(prefix + "median residual", Id::kIkMedianResidual, r.median_residual_m),
                                 Id::kIkMedianResidual, res);
    s.rows.push_back(design ? by_design(it, design_why) : it);
    s.rows.push_back(design ? by_design(rs, design_why) : rs);
  };
  auto below_row = [&](const IkBatchResult& r) {
    return spread_share("targets below the floor", Id::kIkBelowFloor, Id::kIkTargets, r.below_floor, r.run.count,
                        per_seed(seeds, N, [](R x) { return share(x.ik.below_floor, x.ik.run.count); }));
  };

  steps.step(
      section("ik", "ik", "Inverse kinematics on a five-joint arm",
              "Targets are made by FK of random angles within the limits, so every one is reachable, and each is "
              "solved for position only. armkin's default solver (Levenberg-Marquardt with limit-aware steps and "
              "several seeds) solves all of them to 1e-9 m in a few iterations, where the lesson's damped least "
              "squares stops at its 0.1 mm tolerance; five joints for three coordinates leave the wrist free."),
      [&] { out.ik = seeds.runs[0].ik; },
      [&](LessonSection& s) {
        const IkBatchResult& r = out.ik;
        s.setting = ik_setting(r.method, N);
        s.rows.push_back(ours_only("targets", std::to_string(r.run.count), num(fig(Id::kIkTargets))));
        s.rows.push_back(ours_only("tolerance", sci(r.tolerance_m, 0) + " m", "0.1 mm"));
        ik_rows(s, r, [](R x) -> const IkBatchResult& { return x.ik; }, "", true,
                "armkin's default solver, not the lesson's: it converges quadratically, polishes to 1e-9 m and "
                "restarts from a table of seeds, so it solves every reachable target");
        s.rows.push_back(below_row(r));
        s.why = "our default solver is not the lesson's: it converges quadratically and polishes to 1e-9 m, so it "
                "needs fewer iterations and leaves a far smaller residual (ik --method dls below is the lesson's "
                "solver); " + targets_why;
      });

  const IkOptions dls_preset = IkOptions::dls();
  steps.step(
      section("ik_dls", "ik --method dls", "The lesson's solver, damped least squares",
              "The lesson's update, J^T (J J^T + lambda^2 I)^-1 e with every step clipped into the joint limits and "
              "random restarts, run on the same targets. The lesson does not give its damping: ours, lambda = " +
                  num(dls_preset.lambda) +
                  ", was tuned so that the iterations and the residual land on the lesson's table, so agreement "
                  "there is by construction; the rows for lambda = " + num(kLowLambda) + " show how much it decides."),
      [&] { out.ik_dls = seeds.runs[0].dls; },
      [&](LessonSection& s) {
        s.setting = ik_setting(IkMethod::kDls, N);
        s.setting.damping_lambda = dls_preset.lambda;
        s.setting.damping_note = "tuned so that the preset lands on the lesson's table (198 of 200 solved, median 16 "
                                 "iterations, median residual 0.05 mm); the lesson does not say its own";
        s.rows.push_back(ours_only("tolerance", sci(out.ik_dls.tolerance_m, 0) + " m", "0.1 mm"));
        ik_rows(s, out.ik_dls, [](R x) -> const IkBatchResult& { return x.dls; }, "", false, "");
        ik_rows(s, seeds.runs[0].dls_low, [](R x) -> const IkBatchResult& { return x.dls_low; },
                "lambda = " + num(kLowLambda) + ": ", false, "");
        s.why = "lambda = " + num(dls_preset.lambda) + " was chosen to land on the lesson's table; the residual "
                "depends on where inside the 0.1 mm tolerance each run stops, and " + targets_why;
        s.show_why = true;
      });

  steps.step(
      section("ik_usable", "ik --usable", "Reachable is not usable",
              "Joint limits say which configurations the mechanism can hold, not where it is sensible to be: about "
              "a quarter of the reachable targets lie below the floor. With --usable a solution is accepted only "
              "when MuJoCo's collision detection finds no arm geom in the floor, and the solver restarts until it "
              "finds one; a target under the floor has none."),
      [&] { out.ik_usable = seeds.runs[0].usable; },
      [&](LessonSection& s) {
        const IkBatchResult& r = out.ik_usable;
        s.setting = ik_setting(r.method, N);
        s.rows.push_back(below_row(r));
        s.rows.push_back(ours_only("targets with a usable solution", std::to_string(r.usable) + " of " + std::to_string(r.run.count),
                                   "at most " + num(fig(Id::kIkTargets) - fig(Id::kIkBelowFloor)) + " (implied)"));
        s.rows.push_back(ours_only("solutions turned down by the floor check", std::to_string(r.rejected)));
        s.why = targets_why;
      });

  WorkspaceConfig ws;
  ws.model = config.model;
  ws.samples = n.workspace_samples;
  ws.voxel = n.workspace_voxel;
  ws.usable = true;
  ws.direction = true;  // the tool's z axis within 10 degrees of straight down: picking from a table
  ws.seed = config.seed;
  ws.ik_targets = n.ik_targets;
  ws.maps = true;  // the report draws them
  steps.step(
      section("workspace", "workspace", "Reachable is not usable, mapped",
              "The lesson's third check-yourself question: joint limits describe the mechanism alone, and any "
              "workspace you quote has to be intersected with the scene. Joint space is sampled within the "
              "limits and the tool point binned into voxels; a sample is usable when the tool is above the floor "
              "and no arm geom reaches below it (armkin's own FK of the geoms' frames). The IK targets above are "
              "plotted on the maps, red when below the floor."),
      [&] { out.workspace = run_workspace(ws); },
      [&](LessonSection& s) {
        const WorkspaceResult& r = out.workspace;
        s.rows.push_back(ours_only("joint-space samples", std::to_string(r.samples)));
        s.rows.push_back(ours_only("reachable volume", format_number("%.1f L", r.reachable.all)));
        s.rows.push_back(ours_only("usable volume",
                                   format_fixed(r.usable.all, 1) + " L (" + format_fixed(100 * r.usable_fraction(), 0) + "% of reachable)"));
        s.rows.push_back(ours_only("pointing down within 10 deg", format_number("%.2f L", r.dexterous.all)));
        s.rows.push_back(ours_only("change from 1/2 to all samples",
                                   format_fixed(100 * r.reachable.change(), 1) + "% / " + format_fixed(100 * r.usable.change(), 1) + "%"));
        s.why = format_number("the lesson draws no map; these are ours, on %.0f mm voxels", r.voxel * 1000);
      });
}

// The kp sweep of --seed as `armkin kp-sweep` reports it, from its runs at each gain.
KpSweepResult kp_sweep_of(const SeedRun& run) {
  KpSweepResult out;
  const SettleResult& first = run.kp.front();
  out.run = first.run;
  out.engine = first.engine;
  out.seconds = first.seconds;
  out.gravity_comp = first.gravity_comp;
  out.start = first.start;
  out.method = first.method;
  for (const SettleResult& r : run.kp)
    out.rows.push_back({r.kp, r.free, r.contact, r.self_contact.poses, r.unsettled, r.predicted_over_measured});
  return out;
}

void run_physics(const LessonConfig& config, const Counts& n, Steps& steps, LessonResult& out, const SeedRuns& seeds) {
  (void)n;
  const int N = out.seeds, P = out.physics_seeds;
  using R = const SeedRun&;
  const std::string draw_why = "our targets come from our own random angles (seeds " + std::to_string(config.seed) +
                               " and on), we run MuJoCo " + mj::version() +
                               " (the lesson ran MuJoCo 3), and the embedded model is mesh-free, which changes which "
                               "poses touch the floor";
  steps.step(
      section("settle", "settle", "Where the agreement stops",
              "Each IK solution is written into the position servos' setpoints and two seconds of physics run. In "
              "free space a proportional servo has to keep a small error to hold the arm up against gravity, so "
              "the tip stops a fraction of a millimetre short; where the solution lies inside the floor, contact "
              "stops the arm tens of millimetres away. Gravity torque divided by kp, mapped through the Jacobian, "
              "predicts the free-space gap. The lesson does not say where its 2 s of physics start; the setting "
              "closest to its figures, compared here and in the two sections after it, commands its "
              "damped-least-squares solutions and starts each run at rest at the solution (from the home pose the "
              "arm meets the floor on its way down, and the floor gap more than doubles: the extra row)."),
      [&] { out.settle = seeds.runs[0].settle; },
      [&](LessonSection& s) {
        const SettleResult& r = out.settle;
        s.setting = physics_setting(r, N);
        // Pose counts scale with the number of targets: compare shares of the commanded poses.
        s.rows.push_back(spread_share("free-space poses", Id::kFreePoses, Id::kSettleTrials, r.free.poses, r.solved,
                                      per_seed(seeds, N, [](R x) { return share(x.settle.free.poses, x.settle.solved); })));
        s.rows.push_back(spread_figure(compare_to("free space, median gap", Id::kFreeMedian, r.free.median_gap_m), Id::kFreeMedian,
                                       per_seed(seeds, N, [](R x) { return x.settle.free.median_gap_m; })));
        s.rows.push_back(spread_figure(compare_to("free space, worst gap", Id::kFreeWorst, r.free.worst_gap_m), Id::kFreeWorst,
                                       per_seed(seeds, N, [](R x) { return x.settle.free.worst_gap_m; })));
        s.rows.push_back(spread_share("floor-contact poses", Id::kFloorPoses, Id::kSettleTrials, r.contact.poses, r.solved,
                                      per_seed(seeds, N, [](R x) { return share(x.settle.contact.poses, x.settle.solved); })));
        s.rows.push_back(spread_figure(compare_to("floor contact, median gap", Id::kFloorMedian, r.contact.median_gap_m),
                                       Id::kFloorMedian, per_seed(seeds, N, [](R x) { return x.settle.contact.median_gap_m; })));
        s.rows.push_back(spread_figure(compare_to("floor contact, worst gap", Id::kFloorWorst, r.contact.worst_gap_m),
                                       Id::kFloorWorst, per_seed(seeds, N, [](R x) { return x.settle.contact.worst_gap_m; })));
        s.rows.push_back(ours_only("arm touching itself / unsettled", std::to_string(r.self_contact.poses) + " / " + std::to_string(r.unsettled)));
        s.rows.push_back(ours_only("predicted / measured, free space (median)", format_fixed(r.predicted_over_measured, 3)));
        const SettleResult& home = seeds.settle_home;
        s.rows.push_back(by_design(compare_to("extra, default solver from home: floor contact, median gap", Id::kFloorMedian,
                                              home.contact.median_gap_m),
                                   "armkin's default solver with the physics starting at the home pose (settle's "
                                   "defaults), not the compared setting: the arm meets the floor on its way down"));
        s.why = "we compare the setting closest to the lesson, which does not say where its 2 s start: the lesson's "
                "DLS solutions with the physics starting at rest at each solution (settle --method dls --start "
                "solution); " + draw_why + "; we also count self-contact and unsettled poses apart, where the lesson "
                "has only two groups";
        s.show_why = true;  // the setting compared is worth saying even when every row agrees
      });

  steps.step(
      section("kp_sweep", "kp-sweep", "Raising the servo gain",
              "A stiffer servo needs a smaller angle error to produce the same holding torque, so the free-space gap "
              "falls roughly as 1/kp. The contact gap hardly moves: there the floor, not the gain, decides where "
              "the arm stops. Too stiff a servo oscillates at the physics timestep and does not settle at all: "
              "that gain has no gap to plot."),
      [&] { out.kp_sweep = kp_sweep_of(seeds.runs[0]); },
      [&](LessonSection& s) {
        const KpSweepResult& r = out.kp_sweep;
        s.setting = physics_setting(seeds.runs[0].kp.front(), P);
        s.setting.kp = NAN;
        s.setting.kp_list = kDefaultKpList;
        const SettleResult& any = seeds.runs[0].kp.front();
        const double timestep = any.steps > 0 ? any.seconds / any.steps : NAN;  // the model's opt.timestep
        const double kp_model = fig(Id::kKpModel), kp_stiff = fig(Id::kKpStiff);
        int base = -1, stiff = -1;
        for (size_t k = 0; k < kDefaultKpList.size(); ++k) {
          if (std::abs(kDefaultKpList[k] - kp_model) < 1e-6) base = static_cast<int>(k);
          if (std::abs(kDefaultKpList[k] - kp_stiff) < 1e-6) stiff = static_cast<int>(k);
        }
        const std::string from_to = "kp " + num(kp_model) + " to " + num(kp_stiff);
        if (base >= 0 && stiff >= 0) {
          auto change = [&](R x, bool free) {
            const GroupStats& a = free ? x.kp[base].free : x.kp[base].contact;
            const GroupStats& b = free ? x.kp[stiff].free : x.kp[stiff].contact;
            return b.median_gap_m / a.median_gap_m - 1;
          };
          const KpRow& rb = r.rows[base];
          const KpRow& rs = r.rows[stiff];
          const double f = rs.free.median_gap_m / rb.free.median_gap_m - 1;
          const double c = rs.contact.median_gap_m / rb.contact.median_gap_m - 1;
          // The lesson gives a direction: the free-space median shrinks (by 30 % at least, our
          // reading), the contact median does not (within 25 % of no change).
          LessonRow fr{"free-space median, " + from_to, "shrinks",
                       metres(rb.free.median_gap_m) + " to " + metres(rs.free.median_gap_m) + format_number(" (%+.0f %%)", 100 * f),
                       true, f <= fig(Id::kKpFreeChange), LessonRule::kAtMost, fig(Id::kKpFreeChange), f};
          s.rows.push_back(with_spread(fr, -INFINITY, fig(Id::kKpFreeChange),
                                       per_seed(seeds, P, [&](R x) { return change(x, true); }), "fraction"));
          const auto& contact = lesson_figure(Id::kKpContactChange);
          LessonRow cr{"floor-contact median, " + from_to, "does not shrink",
                       metres(rb.contact.median_gap_m) + " to " + metres(rs.contact.median_gap_m) + format_number(" (%+.0f %%)", 100 * c),
                       true, std::abs(c - contact.value) < contact.tolerance, LessonRule::kWithin, contact.value, c,
                       contact.tolerance};
          s.rows.push_back(with_spread(cr, contact.value - contact.tolerance, contact.value + contact.tolerance,
                                       per_seed(seeds, P, [&](R x) { return change(x, false); }), "fraction"));
        }
        // One row per gain: stable or not over every seed of the sweep.
        for (size_t k = 0; k < kDefaultKpList.size(); ++k) {
          int unsettled = 0, solved = 0;
          for (int i = 0; i < P; ++i) {
            unsettled += seeds.runs[i].kp[k].unsettled;
            solved += seeds.runs[i].kp[k].solved;
          }
          const KpRow& row = r.rows[k];
          const double u = share(unsettled, solved);
          const bool stable = stable_gain(u);
          const std::string text =
              stable ? metres(row.free.median_gap_m) + " (floor contact " + metres(row.contact.median_gap_m) + ")"
                     : "unstable (the servo oscillates at the timestep " + format_g(timestep) + " s)";
          LessonRow g = ours_only("kp " + num(row.kp) + ", free-space median gap", text);
          g.kp = row.kp;
          g.unsettled_share = u;
          g.stable = stable;
          if (stable && row.free.poses > 0)
            g = with_spread(g, NAN, NAN, per_seed(seeds, P, [&](R x) { return x.kp[k].free.median_gap_m; }), "m");
          s.rows.push_back(g);
        }
        s.why = "the lesson reports only the direction of the change, for kp " + num(kp_stiff) + " against the model's " +
                num(kp_model) + "; a gain at which more than a quarter of the poses do not settle is marked unstable, "
                "not plotted as a gap";
        s.show_why = true;
      });

  const double dls_residual = out.ik_dls.median_residual_m;
  steps.step(
      section("gravity_comp", "settle --gravity-comp", "Gravity compensation",
              "Adding the gravity torque as a feed-forward removes the reason for the free-space error, so the "
              "free-space gap falls to what the solver left: the dls solutions stop up to 0.1 mm from their "
              "targets, and the joints' friction loss divided by kp bounds the rest. In contact the servo still "
              "pushes towards a pose inside the floor, so the contact gap stays."),
      [&] { out.settle_gravity_comp = *seeds.runs[0].gc; },
      [&](LessonSection& s) {
        const SettleResult& r = out.settle_gravity_comp;
        s.setting = physics_setting(r, P);
        // "was": the same setting without the feed-forward (the settle section), on the same targets.
        auto was = [](double v) { return std::isfinite(v) ? " (was " + metres(v) + ")" : std::string(); };
        LessonRow free = ours_only("free space, median gap", metres(r.free.median_gap_m) + was(out.settle.free.median_gap_m));
        free = with_spread(free, NAN, NAN, per_seed(seeds, P, [](R x) { return x.gc->free.median_gap_m; }), "m");
        free.why = "with dls the gap cannot fall below the solver's residual (median " + metres(dls_residual) +
                   " in ik --method dls): the feed-forward removes the sag, not the distance the solver left";
        s.rows.push_back(free);
        s.rows.push_back(with_spread(ours_only("floor contact, median gap", metres(r.contact.median_gap_m) +
                                                                             was(out.settle.contact.median_gap_m)),
                                     NAN, NAN, per_seed(seeds, P, [](R x) { return x.gc->contact.median_gap_m; }), "m"));
        s.rows.push_back(ours_only("friction-loss band, median", metres(r.friction_band_median_m)));
        s.rows.push_back(ours_only("extra, default solver from home: free space, median gap",
                                   metres(seeds.gc_home.free.median_gap_m) + " (its solutions stop 1e-12 m from the target, so the feed-forward leaves next to nothing)"));
        s.why = "the lesson gives no figure with compensation; with dls a compensated free-space gap cannot fall "
                "below the solver's residual (median " + metres(dls_residual) + ")";
        s.show_why = true;
      });
}

// The lesson's ladder: ladder_rungs' four, then for scale the broken chain.
std::vector<LessonRow> lesson_ladder(const LessonResult& r) {
  std::vector<LadderRung> rungs = ladder_rungs(r.fk, r.eps, r.settle);
  rungs.push_back({Id::kBreakMedian,
                   {"for scale: a swapped link offset (break, median)", r.broken.swap.median_m, "m",
                    "break, median tip move of " + std::to_string(r.broken.run.count) + " poses", fig(Id::kBreakMedian)}});
  std::vector<LessonRow> out;
  for (const auto& rung : rungs) {
    const double ours = rung.row.value;
    if (!rung.figure) {  // no lesson figure to compare with: ours alone
      out.push_back(ours_only(rung.row.name, sci(ours) + " " + rung.row.unit));
      out.back().value = ours;
      continue;
    }
    const auto& f = lesson_figure(*rung.figure);
    // Each rung prints as the lesson's own ladder does (it rounds the contact one to millimetres).
    std::string lesson_text, ours_text;
    switch (*rung.figure) {
      case Id::kFkWorstPosition: lesson_text = num(f.value) + " m"; break;
      case Id::kFreeMedian: lesson_text = num(1e3 * f.value) + " mm"; break;
      case Id::kFloorMedian: lesson_text = format_number("%.0f mm", 1e3 * f.value); break;
      case Id::kBreakMedian: lesson_text = "about " + num(f.value) + " m"; break;
      default: lesson_text = sci(f.value, 1) + " " + f.unit; break;
    }
    if (!std::isfinite(ours)) {
      out.push_back(ours_only(rung.row.name, "not measured in this build", lesson_text));
      continue;
    }
    ours_text = std::string(f.unit) == "m/rad"      ? sci(ours) + " m/rad"
                : rung.figure == Id::kBreakMedian ? format_number("%.3f m", ours)
                                                  : metres(ours);
    out.push_back(rung.figure == Id::kFkWorstPosition
                      ? rounding_to(rung.row.name, *rung.figure, ours, lesson_text, ours_text)
                      : compare(rung.row.name, f.value, ours, f.tolerance, lesson_text, ours_text));
  }
  return out;
}

}  // namespace

LessonResult run_lesson(const LessonConfig& config) {
  LessonResult out;
  out.model = config.model.empty() ? mj::default_model_path() : config.model;
  out.mujoco_version = mj::version();
  out.seed = config.seed;
  out.quick = config.quick;
  const Counts n = counts_for(config.quick);
  if (config.seeds < 0 || config.seeds > kMaxSeeds)
    throw ParamError("{seeds} must be from 1 to "_marks + std::to_string(kMaxSeeds) + ", got " + std::to_string(config.seeds));
  out.seeds = config.seeds > 0 ? config.seeds : config.quick ? kQuickSeeds : kDefaultSeeds;
  out.physics_seeds = std::min(out.seeds, kPhysicsSweepSeeds);
  const auto t0 = Clock::now();
  Steps steps(config, out);
  run_fk(config, n, steps, out);
  run_jacobians(config, n, steps, out);
  // Everything that depends on the draw, once per seed, on the pool; the sections below read it.
  steps.note("seeds (" + std::to_string(out.seeds) + ")");
  const auto t_seeds = Clock::now();
  const SeedRuns seeds = run_seeds(config, n, out.seeds, out.physics_seeds);
  out.seeds_seconds = std::chrono::duration<double>(Clock::now() - t_seeds).count();
  run_ik(config, n, steps, out, seeds);
  run_physics(config, n, steps, out, seeds);
  out.ladder = lesson_ladder(out);
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

std::string LessonSetting::text() const {
  std::vector<std::string> parts;
  if (!method.empty()) parts.push_back("method " + method);
  if (std::isfinite(damping_lambda)) parts.push_back("damping_lambda " + format_g(damping_lambda) + " m");
  if (!start.empty()) parts.push_back("start " + start);
  if (std::isfinite(kp)) parts.push_back("kp " + format_g(kp) + " N m/rad");
  if (!kp_list.empty()) {
    std::string k;
    for (double v : kp_list) k += (k.empty() ? "" : ", ") + format_g(v);
    parts.push_back("kp " + k + " N m/rad");
  }
  if (gravity_comp) parts.push_back(std::string("gravity_comp ") + (*gravity_comp ? "on" : "off"));
  if (seeds > 0) parts.push_back("seeds " + std::to_string(seeds));
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

}  // namespace armkin::experiments
