// The lesson report (`armkin lesson`'s report.html and report.md): its sections, rows and figures,
// and the two renderings of it.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "armkin/experiments/lesson/lesson.hpp"

namespace armkin::experiments::lesson {

// One row of a "lesson against ours" table: run_lesson's.
using Row = experiments::LessonRow;

struct Figure {
  std::string file;     // "ladder.svg", relative to the report directory
  std::string caption;
  std::string svg;      // the <svg> element (inline in report.html); empty for a picture
  // A rendered picture: the PNG file's bytes, written next to report.html and referenced by it
  // (<img src="FILE">) and by report.md; width and height in pixels.
  std::string png;
  int width = 0, height = 0;
  bool is_picture() const { return !png.empty(); }
};

// One experiment as the report shows it: run_lesson's section, with the experiment's own table
// and the figures drawn from its result.
struct Section : experiments::LessonSection {
  std::string terminal;  // the experiment's own table, as `armkin <command>` prints it
  std::vector<Figure> figures;
};

struct Report {
  std::string model, mujoco_version;
  uint64_t seed = 1;
  int seeds = 1;  // the spreads' (LessonResult::seeds)
  bool quick = false;
  double total_seconds = 0;
  std::vector<Row> ladder;      // the error ladder as a table
  std::vector<Figure> overview;  // the ladder figure
  std::vector<Section> sections;  // in the lesson's order
};

// The report as one self-contained HTML page (inline CSS and SVG, nothing fetched).
std::string render_html(const Report& report);
// The same content as Markdown, referring to the SVG files by relative path.
std::string render_markdown(const Report& report);

}  // namespace armkin::experiments::lesson
