// A small SVG chart writer for the lesson report: log or linear axes with labelled ticks and
// titles, line plots with markers and a legend, horizontal bar charts, strip-and-box plots and
// histograms. Output is a self-contained <svg> element (no fonts, scripts or links to fetch),
// well-formed XML with every text escaped.
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "armkin/experiments/workspace.hpp"

namespace armkin::svg {

// Escapes &, <, >, " and ' for XML text and attribute values.
std::string escape(std::string_view text);

// The width a text takes in the charts' sans-serif font at font_px, estimated (0.56 em a
// character): what every chart lays its labels out by.
double text_width(std::string_view text, double font_px);
// text broken at spaces into lines no wider than width (a word wider than that gets a line of its own).
std::vector<std::string> wrap_words(const std::string& text, double width, double font_px);

// The standalone-file form: an XML declaration, then the <svg> element.
std::string as_file(const std::string& svg_element);

struct Axis {
  std::string title;  // with its unit, e.g. "worst |FD - mj_jacSite|, m/rad"
  bool log = false;
  // Range; NaN: fitted to the data (log axes round out to whole decades).
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
};

struct Series {
  std::string name;          // legend entry
  std::vector<double> x, y;  // equal length; points with a non-finite (or, on a log axis, a
                             // non-positive) coordinate are skipped
  std::string color;         // empty: the next palette colour
  bool line = true;
  bool markers = true;
  bool dashed = false;
};

// A vertical reference line at x, labelled.
struct Marker {
  double x = 0;
  std::string label;
};

struct LineChart {
  std::string title;
  Axis x, y;
  std::vector<Series> series;
  std::vector<Marker> vlines;
  int width = 680, height = 420;
};
std::string line_chart(const LineChart& chart);

// Horizontal bars on a value axis (usually log): one row per category, one bar per series in
// each row. A NaN value draws no bar and labels the slot "not measured".
struct BarSeries {
  std::string name;
  std::vector<double> values;  // one per category
  std::string color;
};
struct BarChart {
  std::string title;
  Axis value;
  std::vector<std::string> categories;
  std::vector<BarSeries> series;
  // Printed at the end of each bar; e.g. format the value in its own unit. Empty: none.
  std::vector<std::vector<std::string>> bar_labels;  // [series][category]
  int width = 680;
};
std::string bar_chart(const BarChart& chart);

// One column per group: every value as a jittered dot, over a box from the quartiles with the
// median marked and whiskers to the extremes.
struct Group {
  std::string name;
  std::vector<double> values;
  std::string color;
};
struct StripChart {
  std::string title;
  Axis y;
  std::string x_title;
  std::vector<Group> groups;
  int width = 680, height = 420;
};
std::string strip_chart(const StripChart& chart);

// Counts of whole-number values (e.g. iterations), one bar per value; several series are drawn
// side by side in each bin.
struct HistSeries {
  std::string name;
  std::vector<int> values;
  std::string color;
};
struct Histogram {
  std::string title;
  std::string x_title, y_title;
  std::vector<HistSeries> series;
  // > 0: values at or above it share the last bin, labelled "≥ N", so a long tail stays readable.
  int overflow_at = 0;
  int width = 680, height = 380;
};
std::string histogram(const Histogram& chart);

// Tick positions and labels for an axis spanning [lo, hi] (log: decades; linear: 1-2-5 steps).
struct Tick {
  double value;
  std::string label;  // "" for a minor tick
};
std::vector<Tick> ticks(double lo, double hi, bool log);

// The workspace's heat maps as <svg> elements: samples per cell on a log colour scale, usable cells
// outlined, the floor, the base and the IK targets; top view (x, y) and side view (x, z).
std::string workspace_top(const experiments::WorkspaceResult& r);
std::string workspace_side(const experiments::WorkspaceResult& r);

}  // namespace armkin::svg
