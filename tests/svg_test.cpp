// The lesson report's SVG writer: escaping, ticks, and every chart kind well-formed, with its
// axes labelled and its data drawn where the scales put it.
#include "armkin/experiments/figures/svg.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "armkin/error.hpp"
#include "armkin/experiments/workspace.hpp"
#include "svg_extent.hpp"
#include "xml_check.hpp"
#include "temp_dir.hpp"

namespace {

using armkin::test::parse_xml;
using armkin::test::XmlDoc;
namespace svg = armkin::svg;

// Parses the element and its standalone file form; asks xmllint too when it is installed.
XmlDoc well_formed(const std::string& element, const std::string& stem) {
  const XmlDoc doc = parse_xml(svg::as_file(element));
  EXPECT_TRUE(doc.ok()) << stem << ": " << doc.error;
  const auto path = armkin::test::test_temp_dir() / (stem + ".svg");
  std::ofstream(path) << svg::as_file(element);
  std::string why;
  EXPECT_TRUE(armkin::test::xmllint_ok(path.string(), &why)) << why;
  std::filesystem::remove(path);
  if (doc.ok()) {
    EXPECT_EQ(doc.elements.front().name, "svg");
    EXPECT_EQ(doc.elements.front().attrs.at("xmlns"), "http://www.w3.org/2000/svg");
  }
  return doc;
}

std::vector<std::string> texts_of_class(const XmlDoc& doc, const std::string& cls) {
  std::vector<std::string> out;
  for (const auto* e : doc.with_class(cls)) out.push_back(e->text);
  return out;
}

// The marks drawn inside the <g class="data"> group.
std::vector<const armkin::test::XmlElement*> data_marks(const XmlDoc& doc, const std::string& name) {
  std::vector<const armkin::test::XmlElement*> out;
  for (size_t i = 0; i < doc.elements.size(); ++i) {
    if (doc.elements[i].name != "g" || doc.elements[i].attrs.count("class") == 0 ||
        doc.elements[i].attrs.at("class") != "data")
      continue;
    for (size_t k = i + 1; k < doc.elements.size() && doc.elements[k].depth > doc.elements[i].depth; ++k)
      if (doc.elements[k].name == name) out.push_back(&doc.elements[k]);
  }
  return out;
}

TEST(Svg, EscapesMarkupCharacters) {
  EXPECT_EQ(svg::escape("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  EXPECT_EQ(svg::escape("plain"), "plain");
  EXPECT_EQ(svg::escape(std::string("x\x01y")), "xy");  // control characters are not XML
}

TEST(Svg, LogTicksAreDecadesWithAtMostAboutEightLabels) {
  const auto t = svg::ticks(1e-16, 1, true);
  std::vector<std::string> labels;
  for (const auto& k : t)
    if (!k.label.empty()) labels.push_back(k.label);
  EXPECT_LE(labels.size(), 9u);
  EXPECT_GE(labels.size(), 4u);
  EXPECT_EQ(labels.back(), "10^0");
  for (const auto& k : t) {
    const double d = std::log10(k.value);
    EXPECT_NEAR(d, std::round(d), 1e-9) << "17 decades: no minor ticks, only decades";
  }
  // A short axis gets minor ticks at 2..9.
  const auto short_axis = svg::ticks(1e-4, 1e-2, true);
  EXPECT_EQ(short_axis.size(), 3u + 16u);
}

TEST(Svg, LinearTicksAreOneTwoFiveSteps) {
  const auto t = svg::ticks(0, 10, false);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0].label, "0");
  EXPECT_EQ(t[1].label, "2");
  EXPECT_EQ(t[5].label, "10");
}

TEST(Svg, LineChartLogLogWithLegendAndReferenceLine) {
  svg::LineChart c;
  c.title = "valley <forward & central>";
  c.x.title = "step eps (rad)";
  c.x.log = true;
  c.y.title = "worst |J - mj_jacSite| (m/rad)";
  c.y.log = true;
  svg::Series fwd, cen;
  fwd.name = "forward";
  fwd.x = {1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12};
  fwd.y = {2.2e-3, 2.2e-5, 2.2e-7, 1.8e-8, 1.6e-6, 1.7e-4};
  cen.name = "central \"c\"";
  cen.x = {1e-2, 1e-4, 1e-6, 1e-8};
  cen.y = {1e-5, 0.0, NAN, 1e-8};  // a zero and a NaN cannot be drawn on a log axis: skipped
  c.series = {fwd, cen};
  c.vlines = {{1.49e-8, "sqrt(machine eps)"}};
  const std::string out = svg::line_chart(c);
  const XmlDoc doc = well_formed(out, "line");
  ASSERT_TRUE(doc.ok());

  const auto titles = texts_of_class(doc, "axis-title");
  ASSERT_EQ(titles.size(), 2u);
  EXPECT_EQ(titles[0], "worst |J - mj_jacSite| (m/rad)");
  EXPECT_EQ(titles[1], "step eps (rad)");
  EXPECT_EQ(texts_of_class(doc, "chart-title").at(0), "valley &lt;forward &amp; central&gt;");
  EXPECT_GE(doc.with_class("tick").size(), 8u);
  EXPECT_NE(out.find("sqrt(machine eps)"), std::string::npos);
  EXPECT_NE(out.find("central &quot;c&quot;"), std::string::npos);  // in the legend

  // Series 0 has circle markers, one per point; series 1 squares, one per drawable point.
  const auto circles = data_marks(doc, "circle");
  ASSERT_EQ(circles.size(), 6u);
  EXPECT_EQ(data_marks(doc, "rect").size(), 2u);
  // Larger values sit higher (smaller y); the valley bottom is the lowest forward marker.
  std::vector<double> cy;
  for (const auto* e : circles) cy.push_back(std::stod(e->attrs.at("cy")));
  EXPECT_LT(cy[0], cy[1]);
  EXPECT_LT(cy[1], cy[2]);
  EXPECT_EQ(std::max_element(cy.begin(), cy.end()) - cy.begin(), 3);
  // And smaller steps sit further left on the decreasing-eps data.
  EXPECT_GT(std::stod(circles[0]->attrs.at("cx")), std::stod(circles[5]->attrs.at("cx")));
  EXPECT_EQ(data_marks(doc, "path").size(), 2u);  // one polyline per series
}

TEST(Svg, BarChartDrawsFiniteValuesAndLabelsMissingOnes) {
  svg::BarChart c;
  c.title = "error ladder";
  c.value.title = "gap (m)";
  c.value.log = true;
  c.categories = {"geometry", "FD Jacobian", "servo", "contact"};
  svg::BarSeries lesson, ours;
  lesson.name = "lesson";
  lesson.values = {3.5e-16, 1.8e-8, 2.2e-4, 8.6e-2};
  ours.name = "ours";
  ours.values = {0.0, 1.9e-8, NAN, 1.3e-1};  // exact zero: a stub; NaN: "not measured"
  c.series = {lesson, ours};
  c.bar_labels = {{"3.5e-16 m", "1.8e-8", "0.22 mm", "86 mm"}, {"0 m", "1.9e-8", "", "130 mm"}};
  const std::string out = svg::bar_chart(c);
  const XmlDoc doc = well_formed(out, "bar");
  ASSERT_TRUE(doc.ok());
  EXPECT_EQ(texts_of_class(doc, "axis-title").at(0), "gap (m)");
  EXPECT_EQ(doc.with_class("bar").size(), 7u);
  EXPECT_EQ(doc.with_class("category").size(), 4u);
  EXPECT_NE(out.find("ours: not measured"), std::string::npos);
  // Bar lengths follow the log scale: 86 mm is longer than 0.22 mm, which is longer than 1.8e-8.
  const auto bars = doc.with_class("bar");
  // Row by row: lesson geometry, ours (stub), lesson FD, ours FD, lesson servo, lesson contact, ours.
  const double w_fd = std::stod(bars[2]->attrs.at("width")), w_servo = std::stod(bars[4]->attrs.at("width")),
               w_contact = std::stod(bars[5]->attrs.at("width"));
  EXPECT_LT(w_fd, w_servo);
  EXPECT_LT(w_servo, w_contact);
}

TEST(Svg, StripChartHasOneDotPerPositiveValueAndABoxPerGroup) {
  svg::StripChart c;
  c.title = "settle gaps";
  c.y.title = "gap (m)";
  c.y.log = true;
  c.x_title = "group";
  svg::Group free_space, contact;
  free_space.name = "free space";
  free_space.values = {1e-4, 2e-4, 2.5e-4, 5e-4, -1};  // the negative value is not drawable
  contact.name = "contact";
  contact.values = {0.05, 0.09, 0.2};
  c.groups = {free_space, contact};
  const XmlDoc doc = well_formed(svg::strip_chart(c), "strip");
  ASSERT_TRUE(doc.ok());
  EXPECT_EQ(texts_of_class(doc, "axis-title").size(), 2u);
  EXPECT_EQ(data_marks(doc, "circle").size(), 7u);
  EXPECT_EQ(data_marks(doc, "rect").size(), 2u);  // the boxes
  // Contact dots sit above every free-space dot.
  const auto dots = data_marks(doc, "circle");
  double highest_free = 1e9;
  for (int i = 0; i < 4; ++i) highest_free = std::min(highest_free, std::stod(dots[i]->attrs.at("cy")));
  for (int i = 4; i < 7; ++i) EXPECT_LT(std::stod(dots[i]->attrs.at("cy")), highest_free);
}

TEST(Svg, HistogramCountsWholeNumbers) {
  svg::Histogram h;
  h.title = "IK iterations";
  h.x_title = "iterations";
  h.y_title = "targets";
  svg::HistSeries a, b;
  a.name = "default";
  a.values = {3, 3, 3, 4, 2};
  b.name = "dls";
  b.values = {14, 16, 16};
  h.series = {a, b};
  const std::string out = svg::histogram(h);
  const XmlDoc doc = well_formed(out, "hist");
  ASSERT_TRUE(doc.ok());
  EXPECT_EQ(texts_of_class(doc, "axis-title").size(), 2u);
  EXPECT_EQ(doc.with_class("bar").size(), 5u);  // 2, 3, 4 and 14, 16
  EXPECT_NE(out.find("default: 3 at 3"), std::string::npos);
  EXPECT_NE(out.find("dls: 2 at 16"), std::string::npos);

  // A long tail folds into the last bin.
  h.overflow_at = 10;
  const std::string folded = svg::histogram(h);
  ASSERT_TRUE(well_formed(folded, "hist-overflow").ok());
  EXPECT_NE(folded.find("dls: 3 at \u226510"), std::string::npos);
  EXPECT_NE(folded.find(">\u226510</text>"), std::string::npos);
}

// The lesson's ladder: long category names and value labels at the bars' ends. Every label lies
// inside the chart's box, by the width the charts lay text out with: a long name is wrapped onto
// lines in the label column, a value label that would run off the right edge goes inside its bar.
TEST(Svg, EveryLadderLabelStaysInsideItsBox) {
  svg::BarChart c;
  c.title = "The error ladder: ours beside the lesson's";
  c.value = {"gap (m; m/rad for the Jacobian)", true, 1e-17, 1};
  c.width = 900;
  c.categories = {"geometry: armkin FK vs mj_kinematics", "finite-difference Jacobian (forward, best step)",
                  "position servo settling, free space", "arm pressed into the floor", "gravity torques: ours vs MuJoCo",
                  "for scale: a swapped link offset (break, median)"};
  svg::BarSeries lesson{"lesson", {3.5e-16, 1.8e-8, 2.2e-4, 8.6e-2, NAN, 0.25}, "#9aa4ad"};
  svg::BarSeries ours{"armkin", {3.0e-16, 1.4e-8, 2.7e-4, 6.7e-2, 4.4e-16, 1.0}, "#0072B2"};
  c.series = {lesson, ours};
  c.bar_labels = {{"3.5e-16 m", "1.8e-08 m/rad", "0.22 mm", "86 mm", "", "about 0.25 m"},
                  {"3.02e-16 m", "1.36e-08 m/rad", "0.27 mm", "67.2 mm", "4.44e-16 N m", "1.000 m at the axis end"}};
  const std::string out = svg::bar_chart(c);
  const XmlDoc doc = well_formed(out, "ladder");
  ASSERT_TRUE(doc.ok());
  const auto outside = armkin::test::labels_outside(out);
  std::string all;
  for (const auto& o : outside) all += "\n  " + o;
  EXPECT_TRUE(outside.empty()) << all;
  // The bottom name is on two lines, every word of it kept.
  EXPECT_NE(out.find("<tspan x=\"253.9\" dy=\"0\">for scale: a swapped link offset</tspan>"), std::string::npos) << out;
  EXPECT_NE(out.find(">(break, median)</tspan>"), std::string::npos);
  EXPECT_EQ(doc.with_class("category").size(), 6u);
}

// The check itself can fail: a label past the right edge, one above the top, one turned on end
// past the bottom.
TEST(Svg, TheLabelCheckSeesALabelOutsideTheBox) {
  const std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"200\" height=\"100\" font-size=\"12\">"
                          "<text x=\"150\" y=\"50\">a long label here</text>"
                          "<text x=\"10\" y=\"5\">top</text>"
                          "<text x=\"20\" y=\"90\" text-anchor=\"middle\" transform=\"rotate(-90 20 90)\">on end</text>"
                          "<text x=\"100\" y=\"50\" text-anchor=\"middle\">fits</text></svg>";
  const auto outside = armkin::test::labels_outside(svg);
  ASSERT_EQ(outside.size(), 3u);
  EXPECT_NE(outside[0].find("a long label here"), std::string::npos);
  EXPECT_NE(outside[1].find("top"), std::string::npos);
  EXPECT_NE(outside[2].find("on end"), std::string::npos);
}

TEST(Svg, EmptyChartsAreStillWellFormed) {
  svg::LineChart l;
  l.x.log = l.y.log = true;
  well_formed(svg::line_chart(l), "empty-line");
  svg::BarChart b;
  well_formed(svg::bar_chart(b), "empty-bar");
  svg::StripChart s;
  well_formed(svg::strip_chart(s), "empty-strip");
  svg::Histogram h;
  well_formed(svg::histogram(h), "empty-hist");
}

TEST(Svg, CheckerRejectsBrokenXml) {
  EXPECT_FALSE(parse_xml("<svg><g></svg>").ok());
  EXPECT_FALSE(parse_xml("<svg a=1/>").ok());
  EXPECT_FALSE(parse_xml("<svg>a & b</svg>").ok());
  EXPECT_FALSE(parse_xml("<svg/><svg/>").ok());
  EXPECT_TRUE(parse_xml("<?xml version=\"1.0\"?>\n<svg a=\"&lt;\"><!-- c --><g/>t&amp;</svg>\n").ok());
}

// A workspace run without its maps (WorkspaceConfig::maps false) has no map to draw: a one-line
// error, not a read past the empty maps.
TEST(Svg, WorkspaceViewsNeedTheCountedMaps) {
  armkin::experiments::WorkspaceResult r;
  r.nx = r.ny = r.nz = 3;
  r.voxel = 0.1;
  for (auto view : {svg::workspace_top, svg::workspace_side}) {
    try {
      view(r);
      ADD_FAILURE() << "drew a map that was not counted";
    } catch (const armkin::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("counted no maps"), std::string::npos) << e.what();
    }
  }
  r.top.assign(9, 1);
  r.top_usable.assign(9, 0);
  r.side = r.top;
  r.side_usable = r.top_usable;
  r.grid.assign(27, armkin::experiments::WorkspaceResult::kReached);
  r.envelope_z.assign(3, 0.0);
  r.envelope_r.assign(3, 0.1);
  EXPECT_TRUE(well_formed(svg::workspace_top(r), "top").ok());
  EXPECT_TRUE(well_formed(svg::workspace_side(r), "side").ok());
}

}  // namespace
