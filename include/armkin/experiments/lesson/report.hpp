// `armkin lesson`'s report: run_lesson's result with each experiment's own table, its figures and
// the pictures of the arm, its results.json, and the report directory written from them.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/lesson/lesson.hpp"
#include "armkin/files.hpp"
#include "armkin/experiments/lesson/report_html.hpp"

namespace armkin::experiments::lesson {

struct ReportOptions {
  bool render = true;   // the pictures of the arm (MuJoCo's renderer), when this build can draw
  bool timing = false;  // wall-clock seconds in the IK and workspace tables and JSON
};

struct Built {
  Report report;
  nlohmann::json results;             // results.json, without the wall times
  std::vector<std::string> pictures;  // file names, in the order drawn
  double render_seconds = 0, render_cpu_seconds = 0;
};

Built build_report(const experiments::LessonResult& r, const ReportOptions& options);

// Creates the report directory up front and checks every file the report may write in it
// (check_output_target, against inputs: the model and its includes), so that a bad {out} fails
// before a minute of physics (a ParamError naming it); then removes an older run's results.json
// (it would make a partial report look whole).
std::filesystem::path prepare_report_dir(const std::string& out, const std::vector<InputFile>& inputs);

// Writes every figure, report.html, report.md and results.json (last) into dir, each through
// write_output_file.
void write_report(const std::filesystem::path& dir, const Built& built, const nlohmann::json& results,
                  const std::vector<InputFile>& inputs);

// The lesson's run with its report: the result, the report built from it, results.json as
// written (with config.timing its wall times), and the folder.
struct LessonRun {
  LessonResult lesson;
  Built built;
  nlohmann::json results;
  std::filesystem::path dir;
};

// What `armkin lesson` and Python's lesson() run: the report's folder and files checked before any
// work (prepare_report_dir, against the model's files), the lesson (run_lesson), its report
// (build_report) and every file of it written (write_report).
LessonRun run_lesson_report(const LessonConfig& config);

}  // namespace armkin::experiments::lesson

namespace armkin::experiments {

// The lesson, declared (the registry's entry): the model, seed, quick, seeds and the report's out,
// render and timing; its JSON is results.json.
const Spec<LessonConfig, lesson::LessonRun>& lesson_spec();

}  // namespace armkin::experiments
