// The lesson report's HTML and Markdown renderings: escaping, the why line only where a row
// differs, missing experiments named, figures inline in HTML and by path in Markdown.
#include "armkin/experiments/lesson/report_html.hpp"
#include "armkin/experiments/figures/svg.hpp"

#include <gtest/gtest.h>

#include "xml_check.hpp"

namespace {

using namespace armkin::experiments::lesson;

Report sample() {
  Report r;
  r.model = "/models/a<b>.xml";
  r.mujoco_version = "2.2.2";
  r.seed = 7;
  r.total_seconds = 12.5;
  r.ladder.push_back({"geometry", "3.5e-16 m", "0 m", true, true});
  Section s;
  s.command = "settle";
  s.title = "Where the agreement stops";
  s.explanation = "Servo & contact: \"gaps\" <differ>.";
  s.rows.push_back({"free | median", "0.22 mm", "0.218 mm", true, true});
  s.rows.push_back({"contact median", "86.3 mm", "196 mm", true, false});
  s.why = "different <targets>";
  s.terminal = "table <raw> & | pipes\n";
  s.figures.push_back({"gaps.svg", "gaps per pose", "<svg xmlns=\"http://www.w3.org/2000/svg\"><title>t</title></svg>", "", 0, 0});
  r.sections.push_back(s);
  Section agree = s;
  agree.command = "break";
  agree.rows = {{"median", "0.25 m", "0.263 m", true, true}};
  agree.why = "never shown";
  agree.figures.clear();
  r.sections.push_back(agree);
  Section missing;
  missing.command = "ik --usable";
  missing.title = "Reachable is not usable";
  missing.available = false;
  r.sections.push_back(missing);
  return r;
}

TEST(ReportHtml, EscapesTextAndInlinesFigures) {
  const std::string html = render_html(sample());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("/models/a&lt;b&gt;.xml"), std::string::npos);
  EXPECT_NE(html.find("Servo &amp; contact: &quot;gaps&quot; &lt;differ&gt;."), std::string::npos);
  EXPECT_NE(html.find("table &lt;raw&gt; &amp; | pipes"), std::string::npos);
  EXPECT_EQ(html.find("<raw>"), std::string::npos);
  EXPECT_NE(html.find("<svg xmlns=\"http://www.w3.org/2000/svg\"><title>t</title></svg>"), std::string::npos);
  EXPECT_NE(html.find("gaps per pose (gaps.svg)"), std::string::npos);
  // The why line appears once: for the section that differs, not for the one that agrees.
  EXPECT_NE(html.find("different &lt;targets&gt;"), std::string::npos);
  EXPECT_EQ(html.find("never shown"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"differ\">"), std::string::npos);
  EXPECT_NE(html.find("does not include this experiment"), std::string::npos);
  EXPECT_NE(html.find("seed 7"), std::string::npos);
  // The body (between <body> and </body>) is balanced XML as well, so the page parses cleanly.
  const size_t b0 = html.find("<body>"), b1 = html.find("</body>");
  ASSERT_NE(b0, std::string::npos);
  ASSERT_NE(b1, std::string::npos);
  const auto doc = armkin::test::parse_xml(html.substr(b0, b1 + 7 - b0));
  EXPECT_TRUE(doc.ok()) << doc.error;
}

TEST(ReportHtml, AWhyMarkedShownAppearsWhenEveryRowAgrees) {
  Report r = sample();
  r.sections[1].why = "the setting compared";
  r.sections[1].show_why = true;
  EXPECT_TRUE(r.sections[1].why_shown());
  EXPECT_FALSE(r.sections[1].differs());
  const std::string html = render_html(r), md = render_markdown(r);
  EXPECT_NE(html.find("<b>How we compare:</b> the setting compared"), std::string::npos);
  EXPECT_NE(md.find("**How we compare:** the setting compared"), std::string::npos);
  EXPECT_NE(md.find("**Why we differ:** different <targets>"), std::string::npos);  // the other one unchanged
}

TEST(ReportMarkdown, ReferencesFiguresAndEscapesPipes) {
  const std::string md = render_markdown(sample());
  EXPECT_EQ(md.rfind("# armkin", 0), 0u);
  EXPECT_NE(md.find("![gaps per pose](gaps.svg)"), std::string::npos);
  EXPECT_NE(md.find("| free \\| median | 0.22 mm | 0.218 mm | agrees |"), std::string::npos);
  EXPECT_NE(md.find("| contact median | 86.3 mm | 196 mm | **differs** |"), std::string::npos);
  EXPECT_NE(md.find("**Why we differ:** different <targets>"), std::string::npos);
  EXPECT_EQ(md.find("never shown"), std::string::npos);
  EXPECT_NE(md.find("## 3. Reachable is not usable (`armkin ik --usable`)"), std::string::npos);
  EXPECT_NE(md.find("```text\ntable <raw> & | pipes\n```"), std::string::npos);
  EXPECT_EQ(md.find("<svg"), std::string::npos) << "Markdown refers to the files, it does not inline them";
}

}  // namespace
