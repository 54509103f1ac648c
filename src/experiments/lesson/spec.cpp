// lesson's spec: its fields (bound to LessonConfig) and its result's JSON (results.json without
// the report's parts).
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/lesson/lesson.hpp"
#include "armkin/experiments/lesson/report.hpp"

namespace armkin::experiments {

nlohmann::json to_json(const LessonSetting& s) {
  if (s.empty()) return nullptr;
  nlohmann::json j = nlohmann::json::object();
  if (!s.method.empty()) j["method"] = s.method;
  if (std::isfinite(s.damping_lambda)) {
    j["damping_lambda"] = s.damping_lambda;
    j["damping_lambda_note"] = s.damping_note;
  }
  if (!s.start.empty()) j["start"] = s.start;
  if (std::isfinite(s.kp)) j["kp"] = s.kp;
  if (!s.kp_list.empty()) j["kp_list"] = s.kp_list;
  if (s.gravity_comp) j["gravity_comp"] = *s.gravity_comp;
  j["seeds"] = s.seeds;
  return j;
}

nlohmann::json to_json(const LessonRow& r) {
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j{{"quantity", r.quantity}, {"lesson", r.lesson}, {"ours", r.ours}};
  if (r.spread) {
    // The lesson's figure as the rule reads it, in the spread's unit (a range: low and high).
    nlohmann::json lesson = nullptr;
    if (r.rule == LessonRule::kSpread)
      lesson = r.lesson_low == r.lesson_high ? number(r.lesson_low)
                                             : nlohmann::json{{"low", number(r.lesson_low)}, {"high", number(r.lesson_high)}};
    j["spread"] = {{"seeds", r.spread->seeds}, {"median", number(r.spread->median)}, {"p10", number(r.spread->p10)},
                   {"p90", number(r.spread->p90)}, {"unit", r.spread->unit}, {"lesson", lesson}};
  } else {
    j["spread"] = nullptr;
  }
  const std::string v = verdict_of(r);
  j["verdict"] = v.empty() ? nlohmann::json(nullptr) : nlohmann::json(v);
  j["why"] = r.why.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.why);
  if (r.stable) {
    j["kp"] = r.kp;
    j["stable"] = *r.stable;
    j["unsettled_share"] = number(r.unsettled_share);
  }
  return j;
}

nlohmann::json to_json(const LessonResult& r, bool timing) {
  nlohmann::json j{{"command", "lesson"},
                   {"seed", r.seed},
                   {"seeds", r.seeds},
                   {"physics_seeds", r.physics_seeds},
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
  // Every section's rows with their verdicts: what the terminal table, report.html and report.md
  // print (the section's why, when shown, is the one on its compared rows that disagree).
  nlohmann::json sections = nlohmann::json::array();
  for (const auto& s : r.sections) {
    if (!s.available) continue;
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& row : s.rows) rows.push_back(to_json(row));
    sections.push_back({{"id", s.id},
                        {"command", s.command},
                        {"title", s.title},
                        {"setting", to_json(s.setting)},
                        {"rows", rows},
                        {"why", s.why_shown() ? nlohmann::json(s.why) : nlohmann::json(nullptr)}});
  }
  j["sections"] = sections;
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


const Spec<LessonConfig, lesson::LessonRun>& lesson_spec() {
  using C = LessonConfig;
  static const Spec<C, lesson::LessonRun> spec({
      .command = "lesson",
      .summary = "every experiment of the lesson, the lesson's figures beside ours",
      .fields = {seed_field<C>(),
                 Field(&C::quick, "quick", "small counts, so that the run takes a few seconds (for tests)"),
                 Field(&C::seeds, "seeds",
                       "the seeds the draw-dependent rows run over: {seed}, {seed} + 1, ... (default " +
                           std::to_string(kDefaultSeeds) + ", with {quick} " + std::to_string(kQuickSeeds) +
                           "); the kp sweep and gravity compensation run the first " +
                           std::to_string(kPhysicsSweepSeeds) + " at most")
                     .bounds(1, kMaxSeeds)
                     .optional(),
                 Field(&C::out, "out", "report directory (created if missing; its parent must exist)"),
                 Field(&C::render, "render", "the pictures of the arm (MuJoCo's renderer), e.g. to measure what they cost"),
                 Field(&C::timing, "timing", "add wall-clock seconds to results.json (they differ from run to run)")},
      .run = lesson::run_lesson_report,
      .json = [](const lesson::LessonRun& r, const C&) { return r.results; },
      .physics = true,
      .chain = false,  // the lesson's chain is the model's gripper frame: only the model is chosen
      .model_only = true,
  });
  return spec;
}

}  // namespace armkin::experiments
