#include "armkin/experiments/lesson.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <stdexcept>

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
std::string count_of(int a, int b) { return std::to_string(a) + " of " + std::to_string(b); }

double fig(Id id) { return lesson_figure(id).value; }

LessonSection section(std::string command, std::string title, std::string explanation) {
  LessonSection s;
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

constexpr int kSteps = 12;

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

 private:
  const LessonConfig& config_;
  LessonResult& out_;
  int done_ = 0;
};

// ---- the experiments, in the lesson's order ---------------------------------------------------

void run_fk(const LessonConfig& config, const Counts& n, Steps& steps, LessonResult& out) {
  auto fk = config_for(config, &FkDiffConfig::poses, n.fk_poses);
  steps.step(
      section("fk-diff", "Our FK against MuJoCo's",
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
      section("break", "Breaking the chain on purpose",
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
      section("eps-sweep", "The finite-difference valley",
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
      section("jacobian-diff", "The analytic Jacobian against mj_jacSite",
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
      section("rank", "The rank of a five-joint arm",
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

void run_ik(const LessonConfig& config, const Counts& n, Steps& steps, LessonResult& out) {
  // Shares of the lesson's 200 targets against ours (share_of); the count below the floor varies
  // by about +-6 between random draws of 200, hence its wider tolerance in the table.
  const std::string targets_why =
      "the targets are FK of our own random angles (seed " + std::to_string(config.seed) +
      "), not the lesson's, so the counts vary by a few";
  auto ik_rows = [](LessonSection& s, const IkBatchResult& r) {
    s.rows.push_back(share_of("targets solved", Id::kIkSolved, Id::kIkTargets, r.solved, r.run.count));
    s.rows.push_back(compare_to("median iterations", Id::kIkMedianIterations, r.median_iterations,
                                num(fig(Id::kIkMedianIterations)), num(r.median_iterations)));
    s.rows.push_back(compare_to("median residual", Id::kIkMedianResidual, r.median_residual_m));
    s.rows.push_back(share_of("targets below the floor", Id::kIkBelowFloor, Id::kIkTargets, r.below_floor, r.run.count));
  };

  auto ik = config_for(config, &IkBatchConfig::targets, n.ik_targets);
  steps.step(
      section("ik", "Inverse kinematics on a five-joint arm",
              "Targets are made by FK of random angles within the limits, so every one is reachable, and each is "
              "solved for position only. armkin's default solver (Levenberg-Marquardt with limit-aware steps and "
              "several seeds) solves all of them to 1e-9 m in a few iterations, where the lesson's damped least "
              "squares stops at its 0.1 mm tolerance; five joints for three coordinates leave the wrist free."),
      [&] { out.ik = run_ik_batch(ik); },
      [&](LessonSection& s) {
        const IkBatchResult& r = out.ik;
        s.rows.push_back(ours_only("targets", std::to_string(r.run.count), num(fig(Id::kIkTargets))));
        s.rows.push_back(ours_only("tolerance", sci(r.tolerance_m, 0) + " m", "0.1 mm"));
        ik_rows(s, r);
        s.why = "our default solver is not the lesson's: it converges quadratically and polishes to 1e-9 m, so it "
                "needs fewer iterations and leaves a far smaller residual (ik --method dls below is the lesson's "
                "solver); " + targets_why;
      });

  IkBatchConfig dls = ik;
  dls.method = IkMethod::kDls;
  steps.step(
      section("ik --method dls", "The lesson's solver, damped least squares",
              "The lesson's update, J^T (J J^T + lambda^2 I)^-1 e with every step clipped into the joint limits and "
              "random restarts, run on the same targets. It reproduces the lesson's table: nearly every target "
              "solved to 0.1 mm in about fifteen iterations."),
      [&] { out.ik_dls = run_ik_batch(dls); },
      [&](LessonSection& s) {
        s.rows.push_back(ours_only("tolerance", sci(out.ik_dls.tolerance_m, 0) + " m", "0.1 mm"));
        ik_rows(s, out.ik_dls);
        s.why = "the residual depends on where inside the 0.1 mm tolerance each run stops, and " + targets_why;
      });

  IkBatchConfig us = ik;
  us.usable = true;
  steps.step(
      section("ik --usable", "Reachable is not usable",
              "Joint limits say which configurations the mechanism can hold, not where it is sensible to be: about "
              "a quarter of the reachable targets lie below the floor. With --usable a solution is accepted only "
              "when MuJoCo's collision detection finds no arm geom in the floor, and the solver restarts until it "
              "finds one; a target under the floor has none."),
      [&] { out.ik_usable = run_ik_batch(us); },
      [&](LessonSection& s) {
        const IkBatchResult& r = out.ik_usable;
        s.rows.push_back(share_of("targets below the floor", Id::kIkBelowFloor, Id::kIkTargets, r.below_floor, r.run.count));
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
      section("workspace", "Reachable is not usable, mapped",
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

void run_physics(const LessonConfig& config, const Counts& n, Steps& steps, LessonResult& out) {
  // The setting closest to the lesson (docs/physics.md, the solver-by-start table): the lesson's
  // DLS solutions, with the 2 s of physics starting at rest at each solution. `armkin settle`'s
  // default (home start, armkin's solver) is one flag away (docs/physics.md has both, per MuJoCo).
  auto st = config_for(config, &SettleConfig::targets, n.settle_targets);
  st.method = IkMethod::kDls;
  st.start = SettleStart::kSolution;
  steps.step(
      section("settle", "Where the agreement stops",
              "Each IK solution is written into the position servos' setpoints and two seconds of physics run. In "
              "free space a proportional servo has to keep a small error to hold the arm up against gravity, so "
              "the tip stops a fraction of a millimetre short; where the solution lies inside the floor, contact "
              "stops the arm tens of millimetres away. Gravity torque divided by kp, mapped through the Jacobian, "
              "predicts the free-space gap. The lesson does not say where its 2 s of physics start; the setting "
              "closest to its figures, compared here, commands its damped-least-squares solutions and starts each "
              "run at rest at the solution (from the home pose the arm meets the floor on its way down, and the "
              "floor gap more than doubles)."),
      [&] { out.settle = run_settle(st); },
      [&](LessonSection& s) {
        const SettleResult& r = out.settle;
        // Pose counts scale with the number of targets: compare shares of the commanded poses.
        s.rows.push_back(share_of("free-space poses", Id::kFreePoses, Id::kSettleTrials, r.free.poses, r.solved));
        s.rows.push_back(compare_to("free space, median gap", Id::kFreeMedian, r.free.median_gap_m));
        s.rows.push_back(compare_to("free space, worst gap", Id::kFreeWorst, r.free.worst_gap_m));
        s.rows.push_back(share_of("floor-contact poses", Id::kFloorPoses, Id::kSettleTrials, r.contact.poses, r.solved));
        s.rows.push_back(compare_to("floor contact, median gap", Id::kFloorMedian, r.contact.median_gap_m));
        s.rows.push_back(compare_to("floor contact, worst gap", Id::kFloorWorst, r.contact.worst_gap_m));
        s.rows.push_back(ours_only("arm touching itself / unsettled", std::to_string(r.self_contact.poses) + " / " + std::to_string(r.unsettled)));
        s.rows.push_back(ours_only("predicted / measured, free space (median)", format_fixed(r.predicted_over_measured, 3)));
        // The setting in parameter names, as every face spells them alike (a flag's spelling is the
        // CLI's, #26).
        s.rows.push_back(ours_only("setting compared (the closest to the lesson)",
                                   std::string("method ") + armkin::to_string(r.method) + ", start " + to_string(r.start) +
                                       ", MuJoCo " + mj::version(),
                                   "DLS, start not said"));
        s.why = "we compare the setting closest to the lesson, which does not say where its 2 s start: the lesson's "
                "DLS solutions with the physics starting at rest at each solution (settle --method dls --start "
                "solution; from the home pose with armkin's default solver the floor gap more than doubles); our "
                "targets come from our own random angles (seed " + std::to_string(config.seed) + "), we run MuJoCo " +
                mj::version() +
                " (the lesson ran MuJoCo 3), and the embedded model is mesh-free, which changes which poses touch "
                "the floor; we also count self-contact and unsettled poses apart, where the lesson has only two groups";
        s.show_why = true;  // the setting compared is worth saying even when every row agrees
      });

  auto kp = config_for(config, &KpSweepConfig::targets, n.sweep_targets);
  // settle's default setting (home start, default solver) at the model's kp, from the kp sweep's
  // row, for the gravity-compensation section: its targets, free and floor medians.
  int default_targets = 0;
  double default_free = NAN, default_contact = NAN;
  steps.step(
      section("kp-sweep", "Raising the servo gain",
              "A stiffer servo needs a smaller angle error to produce the same holding torque, so the free-space gap "
              "falls roughly as 1/kp. The contact gap hardly moves: there the floor, not the gain, decides where "
              "the arm stops."),
      [&] { out.kp_sweep = run_kp_sweep(kp); },
      [&](LessonSection& s) {
        const KpSweepResult& r = out.kp_sweep;
        const double kp_model = fig(Id::kKpModel), kp_stiff = fig(Id::kKpStiff);
        const KpRow* base = nullptr;
        const KpRow* stiff = nullptr;
        for (const auto& row : r.rows) {
          if (std::abs(row.kp - kp_model) < 1e-6) base = &row;
          if (std::abs(row.kp - kp_stiff) < 1e-6) stiff = &row;
        }
        if (base) {
          default_targets = r.run.count;
          default_free = base->free.median_gap_m;
          default_contact = base->contact.median_gap_m;
        }
        const std::string from_to = "kp " + num(kp_model) + " to " + num(kp_stiff);
        if (base && stiff) {
          const double f = stiff->free.median_gap_m / base->free.median_gap_m - 1;
          const double c = stiff->contact.median_gap_m / base->contact.median_gap_m - 1;
          s.rows.push_back({"free-space median, " + from_to, "shrinks",
                            metres(base->free.median_gap_m) + " to " + metres(stiff->free.median_gap_m) +
                                format_number(" (%+.0f %%)", 100 * f),
                            true, f <= fig(Id::kKpFreeChange), LessonRule::kAtMost, fig(Id::kKpFreeChange), f});
          const auto& contact = lesson_figure(Id::kKpContactChange);
          s.rows.push_back({"floor-contact median, " + from_to, "does not shrink",
                            metres(base->contact.median_gap_m) + " to " + metres(stiff->contact.median_gap_m) +
                                format_number(" (%+.0f %%)", 100 * c),
                            true, std::abs(c - contact.value) < contact.tolerance, LessonRule::kWithin, contact.value,
                            c, contact.tolerance});
        }
        for (const auto& row : r.rows)
          if (row.free.poses == 0)
            s.rows.push_back(ours_only("kp " + num(row.kp), "no free-space pose settled (" + std::to_string(row.unsettled) + " unsettled)"));
        s.why = "the lesson reports only the direction of the change, for kp " + num(kp_stiff) +
                " against the model's " + num(kp_model);
      });

  // Gravity compensation at settle's default setting (home start, armkin's solver, whose 1e-12 m
  // residual leaves the sag alone to remove; the dls solutions stop up to 0.1 mm from the target).
  SettleConfig gc = st;
  gc.gravity_comp = true;
  gc.method = IkMethod::kDefault;
  gc.start = SettleStart::kHome;
  steps.step(
      section("settle --gravity-comp", "Gravity compensation",
              "Adding the gravity torque as a feed-forward removes the reason for the free-space error, so the "
              "free-space gap all but vanishes; what remains is bounded by the joints' friction loss divided by "
              "kp. In contact the servo still pushes towards a pose inside the floor, so the contact gap stays."),
      [&] { out.settle_gravity_comp = run_settle(gc); },
      [&](LessonSection& s) {
        const SettleResult& r = out.settle_gravity_comp;
        // "was": the same setting without the feed-forward (the kp sweep's row at the model's kp),
        // when it ran on the same targets.
        const bool same = default_targets == r.run.count;
        auto was = [same](double v) { return same && std::isfinite(v) ? " (was " + metres(v) + ")" : std::string(); };
        s.rows.push_back(ours_only("free space, median gap", metres(r.free.median_gap_m) + was(default_free)));
        s.rows.push_back(ours_only("floor contact, median gap", metres(r.contact.median_gap_m) + was(default_contact)));
        s.rows.push_back(ours_only("friction-loss band, median", metres(r.friction_band_median_m)));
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
  const auto t0 = Clock::now();
  Steps steps(config, out);
  run_fk(config, n, steps, out);
  run_jacobians(config, n, steps, out);
  run_ik(config, n, steps, out);
  run_physics(config, n, steps, out);
  out.ladder = lesson_ladder(out);
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

nlohmann::json to_json(const LessonResult& r, bool timing) {
  nlohmann::json j{{"command", "lesson"},
                   {"seed", r.seed},
                   {"model", r.model},
                   {"mujoco_version", r.mujoco_version},
                   {"quick", r.quick}};
  nlohmann::json missing = nlohmann::json::array();
  for (const auto& s : r.sections)
    if (!s.available) missing.push_back(s.command);
  j["not_in_this_build"] = missing;
  nlohmann::json ladder = nlohmann::json::array();
  for (const auto& row : r.ladder) ladder.push_back({{"rung", row.quantity}, {"lesson", row.lesson}, {"ours", row.ours}});
  j["ladder"] = ladder;
  // Each experiment's JSON, as `armkin <command> --json` prints it (the IK batches without their
  // per-target arrays).
  nlohmann::json e = nlohmann::json::object();
  for (const auto& s : r.sections) {
    if (!s.available) continue;
    const std::string& c = s.command;
    if (c == "fk-diff") {
      e[c] = to_json(r.fk);
      // The typed-offsets run is stored beside the section's own, under its own command.
      if (r.fk_typed) e["fk-diff --offsets-from text"] = to_json(*r.fk_typed);
    } else if (c == "break") {
      e[c] = to_json(r.broken);
    } else if (c == "eps-sweep") {
      e[c] = to_json(r.eps);
    } else if (c == "jacobian-diff") {
      e[c] = to_json(r.jacobian);
    } else if (c == "rank") {
      e[c] = to_json(r.rank);
    } else if (c == "ik") {
      e[c] = to_json(r.ik, false, timing);
    } else if (c == "ik --method dls") {
      e[c] = to_json(r.ik_dls, false, timing);
    } else if (c == "ik --usable") {
      e[c] = to_json(r.ik_usable, false, timing);
    } else if (c == "workspace") {
      e[c] = to_json(r.workspace, timing);
    } else if (c == "settle") {
      e[c] = to_json(r.settle);
    } else if (c == "kp-sweep") {
      e[c] = to_json(r.kp_sweep);
    } else if (c == "settle --gravity-comp") {
      e[c] = to_json(r.settle_gravity_comp);
    }
  }
  j["experiments"] = e;
  return j;
}

const ExperimentParams& lesson_params() {
  static const ExperimentParams d = [] {
    ExperimentParams e{"lesson",
                       "every experiment of the lesson, the lesson's figures beside ours",
                       {{"seed", ArgKind::kSeed, "1", "", 0, 0, {}, "random seed"},
                        {"quick", ArgKind::kFlag, "", "", 0, 0, {},
                         "small counts, so that the run takes a few seconds (for tests)"}},
                       true};
    e.chain = false;  // the lesson's chain is the model's gripper frame: only the model is chosen
    e.model_only = true;
    return e;
  }();
  return d;
}

LessonConfig lesson_config(const Args& args) {
  LessonConfig c;
  c.model = args.model;
  c.seed = args.seed("seed");
  c.quick = args.flag("quick");
  return c;
}

nlohmann::json run_lesson_json(const Args& args) {
  nlohmann::json j = to_json(run_lesson(lesson_config(args)));
  j["pictures"] = nlohmann::json::array();  // the report and its pictures are the CLI's
  j["pictures_note"] = kPicturesLeftOut;
  return j;
}

}  // namespace armkin::experiments
