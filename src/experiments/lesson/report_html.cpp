// The lesson report as HTML and as Markdown, from the same Report.
#include "armkin/experiments/lesson/report_html.hpp"

#include <fmt/format.h>

#include "armkin/experiments/figures/svg.hpp"

namespace armkin::experiments::lesson {

namespace {

using svg::escape;

// Readable on a laptop, printable on A4: one column, figures scale down, sections do not split.
constexpr const char* kCss = R"(
body { font: 15px/1.5 -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; color: #1f2328;
       max-width: 960px; margin: 0 auto; padding: 1.5em 1.2em 4em; background: #ffffff; }
h1 { font-size: 1.7em; margin-bottom: .2em; }
h2 { font-size: 1.3em; margin-top: 2em; padding-bottom: .2em; border-bottom: 2px solid #0072B2; }
p.meta { color: #57606a; margin-top: 0; }
table { border-collapse: collapse; margin: .8em 0; font-size: 14px; }
th, td { padding: .3em .7em; border-bottom: 1px solid #d0d7de; text-align: left; vertical-align: top; }
th { background: #f0f3f6; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.agree td.verdict { color: #1a7f37; }
tr.differ td.verdict { color: #bc4c00; font-weight: bold; }
tr.differ td.ours { background: #fff1e5; }
tr.design td.verdict { color: #57606a; }
p.setting { color: #57606a; font-size: 14px; }
p.note { font-size: 13px; color: #57606a; margin: .2em 0; }
p.why { background: #fff8c5; border-left: 4px solid #d4a72c; padding: .4em .8em; }
p.missing { color: #57606a; font-style: italic; }
pre { background: #f6f8fa; border: 1px solid #d0d7de; padding: .7em; overflow-x: auto; font-size: 12px;
      line-height: 1.35; }
figure { margin: 1.2em 0; }
figure svg, figure img { max-width: 100%; height: auto; border: 1px solid #eaeef2; }
figcaption { color: #57606a; font-size: 13px; }
details summary { cursor: pointer; color: #0969da; }
@media print {
  body { max-width: none; padding: 0; font-size: 11pt; }
  section, figure, table { break-inside: avoid; }
  pre { white-space: pre-wrap; font-size: 8pt; }
  details > pre { display: block; }
}
)";

std::string verdict(const Row& r) { return experiments::verdict_of(r); }
std::string spread(const Row& r) { return r.spread ? experiments::spread_text(*r.spread) : ""; }
// The row's class: agrees (or within our spread), differs (or outside it), by design.
const char* row_class(const Row& r) {
  if (r.by_design) return "design";
  if (!r.compared) return "";
  return r.agree ? "agree" : "differ";
}
bool any_spread(const std::vector<Row>& rows) {
  for (const auto& r : rows)
    if (r.spread) return true;
  return false;
}
// The rows' own whys ("differs by design", a floor under a gap), after the table.
std::vector<std::pair<std::string, std::string>> row_whys(const std::vector<Row>& rows) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& r : rows)
    if (!r.why.empty()) out.emplace_back(r.quantity, r.why);
  return out;
}

std::string html_table(const std::vector<Row>& rows) {
  const bool spreads = any_spread(rows);
  std::string out = std::string("<table>\n<tr><th>quantity</th><th>lesson</th><th>ours</th>") +
                    (spreads ? "<th>our spread (p10 to p90)</th>" : "") + "<th></th></tr>\n";
  for (const auto& r : rows)
    out += fmt::format(
        "<tr class=\"{}\"><td>{}</td><td class=\"num\">{}</td><td class=\"num ours\">{}</td>{}"
        "<td class=\"verdict\">{}</td></tr>\n",
        row_class(r), escape(r.quantity), escape(r.lesson), escape(r.ours),
        spreads ? "<td class=\"num\">" + escape(spread(r)) + "</td>" : "", verdict(r));
  out += "</table>\n";
  for (const auto& [q, why] : row_whys(rows)) out += "<p class=\"note\"><i>" + escape(q) + "</i>: " + escape(why) + "</p>\n";
  return out;
}

std::string html_figure(const Figure& f) {
  if (f.is_picture())
    return fmt::format("<figure>\n<img src=\"{}\" width=\"{}\" height=\"{}\" alt=\"{}\">\n<figcaption>{} ({})</figcaption>\n</figure>\n",
                       escape(f.file), f.width, f.height, escape(f.caption), escape(f.caption), escape(f.file));
  return "<figure>\n" + f.svg + "<figcaption>" + escape(f.caption) + " (" + escape(f.file) +
         ")</figcaption>\n</figure>\n";
}

// Markdown table cells: a pipe would end the cell.
std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string md_table(const std::vector<Row>& rows) {
  const bool spreads = any_spread(rows);
  std::string out = spreads ? "| quantity | lesson | ours | our spread (p10 to p90) | |\n|---|---:|---:|---:|---|\n"
                            : "| quantity | lesson | ours | |\n|---|---:|---:|---|\n";
  for (const auto& r : rows) {
    const std::string v = verdict(r);
    const std::string shown = r.compared && !r.agree && !r.by_design ? "**" + v + "**" : v;
    out += spreads ? fmt::format("| {} | {} | {} | {} | {} |\n", md_cell(r.quantity), md_cell(r.lesson),
                                 md_cell(r.ours), md_cell(spread(r)), shown)
                   : fmt::format("| {} | {} | {} | {} |\n", md_cell(r.quantity), md_cell(r.lesson), md_cell(r.ours),
                                 shown);
  }
  const auto whys = row_whys(rows);
  if (!whys.empty()) out += "\n";
  for (const auto& [q, why] : whys) out += "- _" + q + "_: " + why + "\n";
  return out;
}

std::string header_line(const Report& r) {
  return fmt::format("MuJoCo {} · model {} · seed {} · spreads over {} seeds ({} to {}){} · {:.1f} s on this machine",
                     r.mujoco_version, r.model, r.seed, r.seeds, r.seed, r.seed + static_cast<uint64_t>(r.seeds) - 1,
                     r.quick ? " · --quick (small counts, for tests)" : "", r.total_seconds);
}

constexpr const char* kIntro =
    "armkin runs every experiment of the lesson \"Your kinematics meets theirs\" on the same arm and puts "
    "the lesson's published figures beside ours. The geometry is checked first, down to rounding, so that "
    "every larger gap further down can be blamed on physics, not on our arithmetic.";

}  // namespace

std::string render_html(const Report& r) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                    "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                    "<title>armkin lesson report</title>\n<style>" +
                    std::string(kCss) + "</style>\n</head>\n<body>\n";
  out += "<h1>armkin: your kinematics meets theirs</h1>\n";
  out += "<p class=\"meta\">" + escape(header_line(r)) + "</p>\n";
  out += "<p>" + escape(kIntro) + "</p>\n";
  out += "<section>\n<h2>The error ladder</h2>\n";
  out += "<p>From the geometry to contact, each rung is a different kind of error, measured by one of the "
         "experiments below. The rungs are orders of magnitude apart, which is what lets each one be "
         "attributed to its cause.</p>\n";
  out += html_table(r.ladder);
  for (const auto& f : r.overview) out += html_figure(f);
  out += "</section>\n";
  int k = 0;
  for (const auto& s : r.sections) {
    ++k;
    out += fmt::format("<section id=\"{}\">\n<h2>{}. {} <small>(<code>armkin {}</code>)</small></h2>\n",
                       escape(s.command), k, escape(s.title), escape(s.command));
    if (!s.available) {
      out += "<p class=\"missing\">This build of armkin does not include this experiment yet.</p>\n</section>\n";
      continue;
    }
    if (!s.setting.empty()) out += "<p class=\"setting\"><b>Setting:</b> " + escape(s.setting.text()) + "</p>\n";
    out += "<p>" + escape(s.explanation) + "</p>\n";
    if (!s.setting.damping_note.empty())
      out += "<p class=\"setting\">damping_lambda: " + escape(s.setting.damping_note) + "</p>\n";
    out += html_table(s.rows);
    if (s.why_shown())
      out += std::string("<p class=\"why\"><b>") + (s.differs() ? "Why we differ:" : "How we compare:") + "</b> " +
             escape(s.why) + "</p>\n";
    for (const auto& f : s.figures) out += html_figure(f);
    out += fmt::format("<details><summary>terminal output ({:.1f} s)</summary>\n<pre>{}</pre>\n</details>\n",
                       s.seconds, escape(s.terminal));
    out += "</section>\n";
  }
  out += "<p class=\"meta\">Written by <code>armkin lesson</code>. The charts are inline SVG made by armkin; the "
         "pictures of the arm are PNG files beside this page, drawn by MuJoCo's own renderer. The page loads nothing "
         "from the network. The same numbers are in results.json.</p>\n";
  return out + "</body>\n</html>\n";
}

std::string render_markdown(const Report& r) {
  std::string out = "# armkin: your kinematics meets theirs\n\n";
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "_" + std::string&&.
  out += '_';
  out += header_line(r);
  out += "_\n\n";
  out += kIntro;
  out += "\n\n";
  out += "## The error ladder\n\nFrom the geometry to contact, each rung is a different kind of error, measured by "
         "one of the experiments below.\n\n";
  out += md_table(r.ladder) + "\n";
  for (const auto& f : r.overview) out += "![" + f.caption + "](" + f.file + ")\n\n";
  int k = 0;
  for (const auto& s : r.sections) {
    ++k;
    out += fmt::format("## {}. {} (`armkin {}`)\n\n", k, s.title, s.command);
    if (!s.available) {
      out += "_This build of armkin does not include this experiment yet._\n\n";
      continue;
    }
    if (!s.setting.empty()) out += "_Setting: " + s.setting.text() + "_\n\n";
    out += s.explanation + "\n\n";
    if (!s.setting.damping_note.empty()) out += "damping_lambda: " + s.setting.damping_note + "\n\n";
    out += md_table(s.rows) + "\n";
    if (s.why_shown()) out += std::string(s.differs() ? "**Why we differ:** " : "**How we compare:** ") + s.why + "\n\n";
    for (const auto& f : s.figures) out += "![" + f.caption + "](" + f.file + ")\n\n";
    out += fmt::format("<details><summary>terminal output ({:.1f} s)</summary>\n\n```text\n{}```\n\n</details>\n\n",
                       s.seconds, s.terminal);
  }
  return out;
}

}  // namespace armkin::experiments::lesson
