// The lesson report (`armkin lesson`'s report.html and report.md): its sections, rows and figures,
// and the two renderings of it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace armkin::cli::lesson {

// One row of a "lesson against ours" table.
struct Row {
  std::string quantity;
  std::string lesson;  // the lesson's published figure; "-" where it gives none
  std::string ours;
  bool compared = false;  // a like-for-like comparison was made
  bool agree = true;      // only meaningful when compared
};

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

// One experiment as the report shows it.
struct Section {
  std::string command;      // e.g. "ik --usable": the key in results.json
  std::string title;
  std::string explanation;  // two or three sentences
  std::vector<Row> rows;
  std::string why;          // one line: why we differ, shown when a compared row disagrees
  bool show_why = false;    // show it even when every row agrees (it says what was compared)
  std::string terminal;     // the experiment's own table, as `armkin <command>` prints it
  std::vector<Figure> figures;
  double seconds = 0;       // wall time of the run
  bool available = true;    // false: this build has no such experiment
  bool why_shown() const { return !why.empty() && (show_why || differs()); }
  bool differs() const {
    for (const auto& r : rows)
      if (r.compared && !r.agree) return true;
    return false;
  }
};

struct Report {
  std::string model, mujoco_version;
  uint64_t seed = 1;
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

}  // namespace armkin::cli::lesson
