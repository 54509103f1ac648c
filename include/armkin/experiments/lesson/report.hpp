// `armkin lesson`'s report: run_lesson's result with each experiment's own table, its figures and
// the pictures of the arm, its results.json, and the report directory written from them.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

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
// (check_output_target, against inputs: the model and its includes), so that a bad --out fails
// before a minute of physics; then removes an older run's results.json (it would make a partial
// report look whole).
std::filesystem::path prepare_report_dir(const std::string& out, const std::vector<InputFile>& inputs);

// Writes every figure, report.html, report.md and results.json (last) into dir, each through
// write_output_file.
void write_report(const std::filesystem::path& dir, const Built& built, const nlohmann::json& results,
                  const std::vector<InputFile>& inputs);

}  // namespace armkin::experiments::lesson
