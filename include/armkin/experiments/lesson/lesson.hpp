// The lesson's run, `run_lesson`: every experiment of the lesson with the lesson's figure beside
// ours (the figures and their comparison rules: lesson/figures.hpp), and its spec. Only the
// registry and apps/ include it.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/ladder/rungs.hpp"
#include "armkin/experiments/lesson/figures.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/experiments/settle.hpp"
#include "armkin/experiments/workspace.hpp"

namespace armkin::experiments {

// ---- the lesson, run ------------------------------------------------------------------------

// How a section's solutions were made and commanded, said once: in its header, its JSON and its
// figures' legends. A field that does not apply is left out (empty, NaN, none).
struct LessonSetting {
  std::string method;                // the IK solver ("default", "dls")
  std::string start;                 // where the physics starts ("home", "solution")
  double kp = NAN;                   // the servos' gain, N m/rad
  std::vector<double> kp_list;       // the kp sweep's gains instead, N m/rad
  std::optional<bool> gravity_comp;  // the gravity feed-forward
  int seeds = 0;                     // the seeds our spread runs over (seed, seed + 1, ...); 0: one run
  double damping_lambda = NAN;       // dls's damping, m
  std::string damping_note;          // how it was chosen
  std::string text() const;          // "method dls, start solution, kp 998.22 N m/rad, ..."
  bool empty() const { return method.empty() && start.empty() && seeds == 0; }
};

// One experiment of the lesson.
struct LessonSection {
  std::string id;           // the step's name with underscores ("ik_dls"): its id in results.json
  std::string command;      // e.g. "ik --usable": the key in results.json's experiments
  std::string title;
  std::string explanation;  // two or three sentences
  LessonSetting setting;
  std::vector<LessonRow> rows;
  std::string why;          // one line: why we differ, shown when a compared row disagrees
  bool show_why = false;    // show it even when every row agrees (it says what was compared)
  double seconds = 0;       // wall time of the run
  bool available = true;    // false: this build has no such experiment
  bool differs() const {
    for (const auto& r : rows)
      if (r.compared && !r.agree && !r.by_design) return true;
    return false;
  }
  bool why_shown() const { return !why.empty() && (show_why || differs()); }
};

struct LessonConfig {
  std::string model;
  uint64_t seed = 1;
  bool quick = false;  // small counts: a few seconds in all
  // The seeds the draw-dependent rows run over: seed, seed + 1, ..., seed + seeds - 1 (the kp
  // sweep and gravity compensation over the first min(seeds, 5)). 0: kDefaultSeeds, or
  // kQuickSeeds with quick.
  int seeds = 0;
  // The report (run_lesson_report, lesson/report.hpp; run_lesson reads none of these): its folder
  // (created if missing; its parent must exist), the pictures of the arm (MuJoCo's renderer), and
  // the wall-clock seconds in results.json (not deterministic).
  std::string out = "lesson-report";
  bool render = true;
  bool timing = false;
  // Called before each experiment (k from 1 to total), e.g. to show progress; may be empty.
  std::function<void(int k, int total, const std::string& command)> on_step;
};

inline constexpr int kDefaultSeeds = 20, kQuickSeeds = 3;
inline constexpr int kMaxSeeds = 1000;
inline constexpr int kPhysicsSweepSeeds = 5;  // the kp sweep's and gravity compensation's at most
// The steps run_lesson reports through on_step: the experiments and the seeds' runs.
inline constexpr int kLessonSteps = 13;

struct LessonResult {
  std::string model;  // the model's path
  std::string mujoco_version;
  uint64_t seed = 1;
  bool quick = false;
  int seeds = 1;               // the spread's seeds (resolved: never 0)
  int physics_seeds = 1;       // the kp sweep's and gravity compensation's
  double seeds_seconds = 0;    // wall time of the seeds' runs (on the pool), inside `seconds`
  double seconds = 0;  // wall time of all the experiments
  std::vector<LessonSection> sections;  // in the lesson's order
  std::vector<LessonRow> ladder;        // the error ladder: ladder_rows' rungs, then the broken chain's

  // The experiments' own results (their tables, JSON and figures), in the order run.
  FkDiffResult fk;
  std::optional<FkDiffResult> fk_typed;  // offsets typed from the XML, unless the model refuses
  std::string fk_typed_error;            // why it refused
  BreakResult broken;
  EpsSweepResult eps;
  JacobianDiffResult jacobian;
  RankResult rank;
  IkBatchResult ik, ik_dls, ik_usable;
  WorkspaceResult workspace;
  SettleResult settle, settle_gravity_comp;
  KpSweepResult kp_sweep;
};

// Runs every experiment of the lesson with its defaults (or --quick counts), in the lesson's
// order. Throws what the experiments throw.
LessonResult run_lesson(const LessonConfig& config);

// One row and one setting as results.json has them.
nlohmann::json to_json(const LessonRow& row);
nlohmann::json to_json(const LessonSetting& setting);

// results.json without the report's parts: command, seed, seeds, model, version, quick, the
// sections (id, title, setting and rows: quantity, lesson, ours, spread, verdict, why), the ladder
// (rung, lesson, ours), the experiments this build lacks, and under "experiments" each experiment's own
// JSON by command (timing: with their wall-clock figures). The pictures and the lesson's wall
// times are the report's to add (`armkin lesson`); Python's lesson() returns this.
nlohmann::json to_json(const LessonResult& r, bool timing = false);
// The pictures' note in results.json when they are not drawn (`lesson --no-render`, render=False).
inline constexpr const char* kPicturesLeftOut = "left out (--no-render)";

}  // namespace armkin::experiments
