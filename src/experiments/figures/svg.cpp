#include "armkin/experiments/figures/svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

#include "armkin/error.hpp"
#include "armkin/experiments/workspace.hpp"
#include "armkin/text.hpp"

namespace armkin::svg {

namespace {

// Okabe-Ito: distinguishable with the common colour-vision deficiencies, and in greyscale print
// helped by the per-series marker shapes.
const char* const kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"};
constexpr int kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);
constexpr const char* kFont = "font-family=\"Helvetica, Arial, sans-serif\"";

std::string colour(const std::string& chosen, int index) {
  return chosen.empty() ? kPalette[index % kPaletteSize] : chosen;
}

std::string num(double v) { return format_fixed(v, 1); }

bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

// Maps data values to pixels along one axis.
struct Scale {
  double lo, hi;    // data range
  double p0, p1;    // pixel positions of lo and hi
  bool log;
  double operator()(double v) const {
    const double t = log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : (v - lo) / (hi - lo);
    return p0 + t * (p1 - p0);
  }
};

double nice_step(double span) {
  const double raw = span / 5;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

// Fits [lo, hi] to the values and the axis settings: whole decades on a log axis, whole steps on
// a linear one. with_zero pins a linear axis to start at 0 (counts).
void fit_range(const Axis& axis, std::vector<double> values, bool with_zero, double& lo, double& hi) {
  values.erase(std::remove_if(values.begin(), values.end(), [&](double v) { return !usable(v, axis.log); }),
               values.end());
  double dmin = values.empty() ? (axis.log ? 1e-3 : 0) : *std::min_element(values.begin(), values.end());
  double dmax = values.empty() ? (axis.log ? 1 : 1) : *std::max_element(values.begin(), values.end());
  if (axis.log) {
    lo = std::isfinite(axis.min) && axis.min > 0 ? axis.min : std::pow(10.0, std::floor(std::log10(dmin) + 1e-9));
    hi = std::isfinite(axis.max) && axis.max > 0 ? axis.max : std::pow(10.0, std::ceil(std::log10(dmax) - 1e-9));
    if (!(hi > lo)) hi = lo * 10;
    return;
  }
  if (with_zero) dmin = std::min(dmin, 0.0);
  if (dmax <= dmin) dmax = dmin + 1;
  const double step = nice_step(dmax - dmin);
  lo = std::isfinite(axis.min) ? axis.min : std::floor(dmin / step + 1e-9) * step;
  hi = std::isfinite(axis.max) ? axis.max : std::ceil(dmax / step - 1e-9) * step;
  if (!(hi > lo)) hi = lo + step;
}

// "10^-8" becomes 10 with a raised exponent; other labels are plain text.
std::string tick_text(const std::string& label) {
  const auto caret = label.find('^');
  if (caret == std::string::npos) return escape(label);
  std::string exp = label.substr(caret + 1);
  if (!exp.empty() && exp[0] == '-') exp = "\u2212" + exp.substr(1);  // a real minus sign
  return escape(label.substr(0, caret)) + "<tspan dy=\"-6\" font-size=\"9\">" + escape(exp) + "</tspan>";
}

// Marker shapes by series index, so that series stay apart in greyscale.
std::string marker(int index, double x, double y, const std::string& fill) {
  const double r = 3.8;
  switch (index % 4) {
    case 0:
      return fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"/>", num(x), num(y), r, fill);
    case 1:
      return fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>", num(x - r), num(y - r),
                         num(2 * r), num(2 * r), fill);
    case 2:
      return fmt::format("<path d=\"M{} {}L{} {}L{} {}Z\" fill=\"{}\"/>", num(x), num(y - r - 1), num(x + r + 0.5),
                         num(y + r), num(x - r - 0.5), num(y + r), fill);
    default:
      return fmt::format("<path d=\"M{} {}L{} {}L{} {}L{} {}Z\" fill=\"{}\"/>", num(x), num(y - r - 1), num(x + r + 1),
                         num(y), num(x), num(y + r + 1), num(x - r - 1), num(y), fill);
  }
}

std::string open_svg(int width, int height, const std::string& title) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" role=\"img\" "
      "aria-label=\"{2}\" {3} font-size=\"12\">\n<title>{2}</title>\n"
      "<rect width=\"{0}\" height=\"{1}\" fill=\"#ffffff\"/>\n"
      "<text class=\"chart-title\" x=\"{4}\" y=\"22\" text-anchor=\"middle\" font-size=\"15\" "
      "font-weight=\"bold\">{2}</text>\n",
      width, height, escape(title), kFont, width / 2);
}

// Grid, ticks and tick labels along the bottom (horizontal) axis of the plot box.
std::string x_axis(const Scale& s, double y_bottom, double y_top, const std::string& title, double title_y) {
  std::string out = "<g class=\"axis x-axis\">\n";
  for (const Tick& t : ticks(s.lo, s.hi, s.log)) {
    const double x = s(t.value);
    const bool major = !t.label.empty();
    out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"{3}\" stroke-width=\"1\"/>\n",
                       num(x), num(y_top), num(y_bottom), major ? "#dddddd" : "#f0f0f0");
    out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#444444\"/>\n", num(x),
                       num(y_bottom), num(y_bottom + (major ? 5 : 3)));
    if (major)
      out += fmt::format("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", num(x),
                         num(y_bottom + 19), tick_text(t.label));
  }
  out += fmt::format("<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"#444444\"/>\n", num(s.p0), num(s.p1),
                     num(y_bottom));
  out += fmt::format("<text class=\"axis-title\" x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"13\">{}</text>\n",
                     num((s.p0 + s.p1) / 2), num(title_y), escape(title));
  return out + "</g>\n";
}

// The same for the left (vertical) axis; s maps to pixel rows.
std::string y_axis(const Scale& s, double x_left, double x_right, const std::string& title, double title_x) {
  std::string out = "<g class=\"axis y-axis\">\n";
  for (const Tick& t : ticks(s.lo, s.hi, s.log)) {
    const double y = s(t.value);
    const bool major = !t.label.empty();
    out += fmt::format("<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\" stroke=\"{3}\" stroke-width=\"1\"/>\n",
                       num(y), num(x_left), num(x_right), major ? "#dddddd" : "#f0f0f0");
    out += fmt::format("<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\" stroke=\"#444444\"/>\n", num(y),
                       num(x_left - (major ? 5 : 3)), num(x_left));
    if (major)
      out += fmt::format("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", num(x_left - 8),
                         num(y + 4), tick_text(t.label));
  }
  out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#444444\"/>\n", num(x_left),
                     num(s.p0), num(s.p1));
  const double mid = (s.p0 + s.p1) / 2;
  out += fmt::format(
      "<text class=\"axis-title\" x=\"{0}\" y=\"{1}\" text-anchor=\"middle\" font-size=\"13\" "
      "transform=\"rotate(-90 {0} {1})\">{2}</text>\n",
      num(title_x), num(mid), escape(title));
  return out + "</g>\n";
}

// A legend column at (x, y): swatch (line and marker, or a block) and name per entry.
struct LegendEntry {
  std::string name, colour;
  int shape;  // marker index; -1 for a filled block
  bool dashed;
};
std::string legend(const std::vector<LegendEntry>& entries, double x, double y) {
  std::string out = "<g class=\"legend\">\n";
  for (size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const double yy = y + 20.0 * static_cast<double>(i);
    if (e.shape < 0) {
      out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"18\" height=\"10\" fill=\"{}\"/>\n", num(x), num(yy - 5),
                         e.colour);
    } else {
      out += fmt::format("<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"{3}\" stroke-width=\"2\"{4}/>\n",
                         num(x - 2), num(x + 20), num(yy), e.colour, e.dashed ? " stroke-dasharray=\"5 3\"" : "");
      out += marker(e.shape, x + 9, yy, e.colour) + "\n";
    }
    out += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", num(x + 26), num(yy + 4), escape(e.name));
  }
  return out + "</g>\n";
}

}  // namespace

double text_width(std::string_view s, double font_px) { return 0.56 * font_px * static_cast<double>(s.size()); }

std::vector<std::string> wrap_words(const std::string& text, double width, double font_px) {
  std::vector<std::string> lines;
  std::string line;
  size_t at = 0;
  while (at < text.size()) {
    const size_t space = text.find(' ', at);
    const std::string word = text.substr(at, space == std::string::npos ? std::string::npos : space - at);
    at = space == std::string::npos ? text.size() : space + 1;
    if (!line.empty() && text_width(line + " " + word, font_px) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = line.empty() ? word : line + " " + word;
    }
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters other than tab and newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') out += c;
    }
  }
  return out;
}

std::string as_file(const std::string& svg_element) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + svg_element;
}

std::vector<Tick> ticks(double lo, double hi, bool log) {
  std::vector<Tick> out;
  if (log) {
    const int d0 = static_cast<int>(std::ceil(std::log10(lo) - 1e-9));
    const int d1 = static_cast<int>(std::floor(std::log10(hi) + 1e-9));
    const int decades = std::max(d1 - d0, 1);
    const int every = (decades + 7) / 8;  // at most about eight labelled decades
    for (int d = d0 - 1; d <= d1; ++d) {
      const double base = std::pow(10.0, d);
      if (base >= lo * (1 - 1e-9) && base <= hi * (1 + 1e-9))
        out.push_back({base, (d % every == 0) ? "10^" + std::to_string(d) : ""});
      // Minor ticks at 2..9 when the axis is short enough for them to be seen.
      if (decades <= 4)
        for (int m = 2; m <= 9; ++m) {
          const double v = m * base;
          if (v > lo * (1 + 1e-9) && v < hi * (1 - 1e-9))
            out.push_back({v, decades <= 1 && (m == 2 || m == 5) ? fmt::format("{}\u00d710^{}", m, d) : ""});
        }
    }
    return out;
  }
  const double step = nice_step(hi - lo);
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
    out.push_back({v, fmt::format("{:g}", std::abs(v) < step * 1e-9 ? 0.0 : v)});
  return out;
}

// The legend's column right of the plot: its swatch, a gap and the widest name, with a margin.
double legend_column(const std::vector<std::string>& names, double at_least) {
  double w = 0;
  for (const auto& n : names) w = std::max(w, text_width(n, 12));
  return std::max(at_least, 18 + 26 + w + 8);
}

std::string line_chart(const LineChart& c) {
  std::vector<std::string> names;
  for (const auto& s : c.series) names.push_back(s.name);
  const double left = 80, right_legend = legend_column(names, 180), top = 40, bottom = 58;
  const double x0 = left, x1 = c.width - right_legend, y0 = top, y1 = c.height - bottom;
  std::vector<double> xs, ys;
  for (const auto& s : c.series) {
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    ys.insert(ys.end(), s.y.begin(), s.y.end());
  }
  for (const auto& m : c.vlines) xs.push_back(m.x);
  Scale sx{0, 1, x0, x1, c.x.log}, sy{0, 1, y1, y0, c.y.log};
  fit_range(c.x, xs, false, sx.lo, sx.hi);
  fit_range(c.y, ys, false, sy.lo, sy.hi);

  std::string out = open_svg(c.width, c.height, c.title);
  out += y_axis(sy, x0, x1, c.y.title, 18);
  out += x_axis(sx, y1, y0, c.x.title, c.height - 14);
  for (const auto& m : c.vlines) {
    if (!usable(m.x, sx.log) || m.x < sx.lo || m.x > sx.hi) continue;
    const double x = sx(m.x);
    out += fmt::format(
        "<g class=\"reference\"><line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#777777\" "
        "stroke-width=\"1.5\" stroke-dasharray=\"2 3\"/>\n<text x=\"{3}\" y=\"{4}\" fill=\"#555555\">{5}</text></g>\n",
        num(x), num(y0), num(y1), num(x + 4), num(y0 + 12), escape(m.label));
  }
  out += "<g class=\"data\">\n";
  std::vector<LegendEntry> entries;
  for (size_t i = 0; i < c.series.size(); ++i) {
    const Series& s = c.series[i];
    const std::string col = colour(s.color, static_cast<int>(i));
    entries.push_back({s.name, col, static_cast<int>(i), s.dashed});
    std::string d, marks;
    bool pen_down = false;
    const size_t n = std::min(s.x.size(), s.y.size());
    for (size_t k = 0; k < n; ++k) {
      if (!usable(s.x[k], sx.log) || !usable(s.y[k], sy.log)) {
        pen_down = false;  // a gap in the line where a point cannot be drawn
        continue;
      }
      const double px = sx(s.x[k]), py = sy(std::clamp(s.y[k], sy.lo, sy.hi));
      d += fmt::format("{}{} {}", pen_down ? "L" : "M", num(px), num(py));
      pen_down = true;
      if (s.markers) marks += marker(static_cast<int>(i), px, py, col);
    }
    out += fmt::format("<g class=\"series\" data-name=\"{}\">\n", escape(s.name));
    if (s.line && !d.empty())
      out += fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"{}/>\n", d, col,
                         s.dashed ? " stroke-dasharray=\"6 4\"" : "");
    out += marks + "\n</g>\n";
  }
  out += "</g>\n";
  out += legend(entries, x1 + 18, y0 + 10);
  return out + "</svg>\n";
}

std::string bar_chart(const BarChart& c) {
  const double bar_h = 16, bar_gap = 3, row_gap = 16, top = 42 + 20.0 * static_cast<double>(c.series.size());
  // A category wider than the label column is wrapped onto lines of the column's width, so that
  // it never runs off the chart's left edge.
  constexpr double kLabelColumn = 280, kLabelPad = 8, kLineHeight = 14;
  std::vector<std::vector<std::string>> cat_lines;
  double label_w = 0;
  for (const auto& cat : c.categories) {
    cat_lines.push_back(wrap_words(cat, kLabelColumn - 20 - kLabelPad, 12));
    for (const auto& l : cat_lines.back()) label_w = std::max(label_w, text_width(l, 12));
  }
  const double x0 = std::min(label_w + 20, kLabelColumn), x1 = c.width - 110.0;
  const size_t ns = c.series.size();
  const double row_h = static_cast<double>(ns) * (bar_h + bar_gap) + row_gap;
  const double y1 = top + row_h * static_cast<double>(c.categories.size());
  const int height = static_cast<int>(y1 + 58);

  std::vector<double> vals;
  for (const auto& s : c.series) vals.insert(vals.end(), s.values.begin(), s.values.end());
  Scale sx{0, 1, x0, x1, c.value.log};
  fit_range(c.value, vals, !c.value.log, sx.lo, sx.hi);

  std::string out = open_svg(c.width, height, c.title);
  std::vector<LegendEntry> entries;
  for (size_t i = 0; i < ns; ++i) entries.push_back({c.series[i].name, colour(c.series[i].color, int(i)), -1, false});
  // The legend runs across under the title.
  out += "<g class=\"legend\">\n";
  double lx = x0;
  for (const auto& e : entries) {
    out += fmt::format("<rect x=\"{}\" y=\"34\" width=\"18\" height=\"10\" fill=\"{}\"/>\n", num(lx), e.colour);
    out += fmt::format("<text x=\"{}\" y=\"43\">{}</text>\n", num(lx + 24), escape(e.name));
    lx += 40 + text_width(e.name, 12);
  }
  out += "</g>\n";
  out += x_axis(sx, y1, top - 6, c.value.title, height - 14);
  out += "<g class=\"data\">\n";
  for (size_t k = 0; k < c.categories.size(); ++k) {
    const double ry = top + row_h * static_cast<double>(k);
    const auto& lines = cat_lines[k];
    const double base = ry + (row_h - row_gap) / 2 + 4 - kLineHeight / 2 * static_cast<double>(lines.size() - 1);
    if (lines.size() == 1) {
      out += fmt::format("<text class=\"category\" x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n",
                         num(x0 - kLabelPad), num(base), escape(c.categories[k]));
    } else {
      out += fmt::format("<text class=\"category\" x=\"{}\" y=\"{}\" text-anchor=\"end\">", num(x0 - kLabelPad), num(base));
      for (size_t i = 0; i < lines.size(); ++i)
        out += fmt::format("<tspan x=\"{}\" dy=\"{}\">{}</tspan>", num(x0 - kLabelPad), i ? num(kLineHeight) : "0",
                           escape(lines[i]));
      out += "</text>\n";
    }
    for (size_t i = 0; i < ns; ++i) {
      const double v = k < c.series[i].values.size() ? c.series[i].values[k] : std::nan("");
      const double by = ry + static_cast<double>(i) * (bar_h + bar_gap);
      std::string label = i < c.bar_labels.size() && k < c.bar_labels[i].size() ? c.bar_labels[i][k] : "";
      if (!std::isfinite(v)) {
        out += fmt::format("<text x=\"{}\" y=\"{}\" fill=\"#888888\" font-style=\"italic\">{}: not measured</text>\n",
                           num(x0 + 6), num(by + bar_h - 4), escape(c.series[i].name));
        continue;
      }
      // Zero (bit-exact) on a log axis: a stub at the axis floor, with its label.
      const double xe = usable(v, sx.log) ? sx(std::clamp(v, sx.lo, sx.hi)) : x0 + 2;
      out += fmt::format("<rect class=\"bar\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>\n", num(x0),
                         num(by), num(std::max(xe - x0, 1.0)), num(bar_h), entries[i].colour);
      // The label after the bar's end; inside it (white) where it would run off the right edge.
      const double lw = text_width(label, 11);
      if (label.empty()) {
      } else if (xe + 4 + lw > c.width - 4 && xe - 4 - lw >= x0) {
        out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"end\" fill=\"#ffffff\">{}</text>\n",
                           num(xe - 4), num(by + bar_h - 4), escape(label));
      } else {
        out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\">{}</text>\n", num(xe + 4), num(by + bar_h - 4),
                           escape(label));
      }
    }
  }
  out += "</g>\n";
  return out + "</svg>\n";
}

std::string strip_chart(const StripChart& c) {
  const double x0 = 80, x1 = c.width - 20.0, y0 = 40, y1 = c.height - 64.0;
  std::vector<double> vals;
  for (const auto& g : c.groups) vals.insert(vals.end(), g.values.begin(), g.values.end());
  Scale sy{0, 1, y1, y0, c.y.log};
  fit_range(c.y, vals, false, sy.lo, sy.hi);

  std::string out = open_svg(c.width, c.height, c.title);
  out += y_axis(sy, x0, x1, c.y.title, 18);
  out += fmt::format("<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"#444444\"/>\n", num(x0), num(x1),
                     num(y1));
  out += fmt::format("<text class=\"axis-title\" x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"13\">{}</text>\n",
                     num((x0 + x1) / 2), c.height - 12, escape(c.x_title));
  out += "<g class=\"data\">\n";
  const double col_w = (x1 - x0) / static_cast<double>(std::max<size_t>(c.groups.size(), 1));
  uint64_t jitter = 0x9E3779B97F4A7C15ull;  // fixed: the same figure every run
  for (size_t gi = 0; gi < c.groups.size(); ++gi) {
    const Group& g = c.groups[gi];
    const std::string col = colour(g.color, static_cast<int>(gi));
    const double cx = x0 + col_w * (static_cast<double>(gi) + 0.5);
    std::vector<double> v;
    for (double x : g.values)
      if (usable(x, sy.log)) v.push_back(x);
    std::sort(v.begin(), v.end());
    out += fmt::format("<g class=\"series\" data-name=\"{}\">\n", escape(g.name));
    out += fmt::format("<text class=\"category\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", num(cx),
                       num(y1 + 18), escape(g.name));
    out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" fill=\"#555555\">n = {}</text>\n", num(cx),
                       num(y1 + 34), v.size());
    if (v.empty()) {
      out += "</g>\n";
      continue;
    }
    auto quantile = [&](double p) {
      const double pos = p * static_cast<double>(v.size() - 1);
      const size_t i = static_cast<size_t>(pos);
      const double f = pos - static_cast<double>(i);
      return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
    };
    const double half = std::min(col_w * 0.28, 60.0);
    for (double x : v) {
      jitter = jitter * 6364136223846793005ull + 1442695040888963407ull;
      const double j = (static_cast<double>(jitter >> 11) / 9007199254740992.0 - 0.5) * 2 * half;
      out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"2.4\" fill=\"{}\" fill-opacity=\"0.45\"/>\n", num(cx + j),
                         num(sy(std::clamp(x, sy.lo, sy.hi))), col);
    }
    const double q1 = sy(quantile(0.25)), q2 = sy(quantile(0.5)), q3 = sy(quantile(0.75));
    const double lo = sy(std::clamp(v.front(), sy.lo, sy.hi)), hi = sy(std::clamp(v.back(), sy.lo, sy.hi));
    const double bx = cx + half + 14;  // the box sits beside the dots, not on top of them
    out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#333333\"/>\n", num(bx + 8), num(lo),
                       num(hi));
    out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"16\" height=\"{}\" fill=\"#ffffff\" stroke=\"#333333\"/>\n",
                       num(bx), num(q3), num(std::max(q1 - q3, 1.0)));
    out += fmt::format("<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"{3}\" stroke-width=\"3\"/>\n",
                       num(bx - 2), num(bx + 18), num(q2), col);
    out += "</g>\n";
  }
  out += "</g>\n";
  return out + "</svg>\n";
}

std::string histogram(const Histogram& c) {
  std::vector<std::string> names;
  for (const auto& s : c.series) names.push_back(s.name);
  const double x0 = 70, x1 = c.width - (c.series.size() > 1 ? legend_column(names, 170) : 20.0), y0 = 40,
               y1 = c.height - 58.0;
  auto bin_of = [&](int v) { return c.overflow_at > 0 ? std::min(v, c.overflow_at) : v; };
  int vmin = 0, vmax = 0;
  bool any = false;
  for (const auto& s : c.series)
    for (int raw : s.values) {
      const int v = bin_of(raw);
      vmin = any ? std::min(vmin, v) : v;
      vmax = any ? std::max(vmax, v) : v;
      any = true;
    }
  std::vector<std::map<int, int>> counts(c.series.size());
  double top_count = 1;
  for (size_t i = 0; i < c.series.size(); ++i)
    for (int v : c.series[i].values) top_count = std::max(top_count, static_cast<double>(++counts[i][bin_of(v)]));
  Scale sy{0, 1, y1, y0, false};
  Axis ya;
  fit_range(ya, {0.0, top_count}, true, sy.lo, sy.hi);
  const int nbins = vmax - vmin + 1;
  const double bin_w = (x1 - x0) / nbins;

  std::string out = open_svg(c.width, c.height, c.title);
  out += y_axis(sy, x0, x1, c.y_title, 18);
  out += "<g class=\"axis x-axis\">\n";
  out += fmt::format("<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"#444444\"/>\n", num(x0), num(x1),
                     num(y1));
  const int every = std::max(1, (nbins + 19) / 20);
  for (int b = vmin; b <= vmax; ++b) {
    const bool overflow = c.overflow_at > 0 && b == c.overflow_at;
    if ((b - vmin) % every != 0 && !overflow) continue;
    if (!overflow && c.overflow_at > 0 && vmax == c.overflow_at && c.overflow_at - b < std::max(every, 2))
      continue;  // leave room for the overflow bin's label
    const double cx = x0 + bin_w * (b - vmin + 0.5);
    out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#444444\"/>\n", num(cx), num(y1),
                       num(y1 + 4));
    out += fmt::format("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}{}</text>\n", num(cx),
                       num(y1 + 18), overflow ? "\u2265" : "", b);
  }
  out += fmt::format("<text class=\"axis-title\" x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"13\">{}</text>\n",
                     num((x0 + x1) / 2), c.height - 14, escape(c.x_title));
  out += "</g>\n<g class=\"data\">\n";
  const double ns = static_cast<double>(std::max<size_t>(c.series.size(), 1));
  std::vector<LegendEntry> entries;
  for (size_t i = 0; i < c.series.size(); ++i) {
    const std::string col = colour(c.series[i].color, static_cast<int>(i));
    entries.push_back({c.series[i].name, col, -1, false});
    out += fmt::format("<g class=\"series\" data-name=\"{}\">\n", escape(c.series[i].name));
    for (const auto& [v, n] : counts[i]) {
      const double bx = x0 + bin_w * (v - vmin) + bin_w * 0.08 + bin_w * 0.84 * static_cast<double>(i) / ns;
      const double y = sy(n);
      out += fmt::format("<rect class=\"bar\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"><title>{}: {} "
                         "at {}{}</title></rect>\n",
                         num(bx), num(y), num(std::max(bin_w * 0.84 / ns, 1.0)), num(y1 - y), col,
                         escape(c.series[i].name), n, c.overflow_at > 0 && v == c.overflow_at ? "\u2265" : "", v);
    }
    out += "</g>\n";
  }
  out += "</g>\n";
  if (c.series.size() > 1) out += legend(entries, x1 + 18, y0 + 10);
  return out + "</svg>\n";
}

// ---- the workspace heat maps (`armkin workspace --out`, the lesson report) --------------------

namespace {

// A colour ramp from dark blue through teal to yellow for t in [0, 1].
std::string ramp(double t) {
  static const double stops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  int c[3];
  for (int k = 0; k < 3; ++k) c[k] = static_cast<int>(std::lround(stops[i][k] + f * (stops[i + 1][k] - stops[i][k])));
  return fmt::format("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]);
}

// One view: counts[(row) * nx + col] over a grid of nx columns (x) and nrows rows (y or z).
std::string heat_map(const experiments::WorkspaceResult& r, bool top) {
  const std::vector<uint32_t>& counts = top ? r.top : r.side;
  const std::vector<uint32_t>& usable = top ? r.top_usable : r.side_usable;
  const int nx = r.nx, nrows = top ? r.ny : r.nz;
  // A run that did not count the maps (WorkspaceConfig::maps) has none to draw.
  if (counts.size() != static_cast<size_t>(nx) * nrows || usable.size() != counts.size())
    throw InputError("the workspace run counted no maps to draw (WorkspaceConfig::maps)");
  const int row_axis = top ? 1 : 2;
  // Crop to the cells with samples, then merge cells so that the map is at most 120 cells wide.
  int c0 = nx, c1 = -1, r0 = nrows, r1 = -1;
  for (int j = 0; j < nrows; ++j)
    for (int i = 0; i < nx; ++i)
      if (counts[static_cast<size_t>(j) * nx + i]) {
        c0 = std::min(c0, i), c1 = std::max(c1, i), r0 = std::min(r0, j), r1 = std::max(r1, j);
      }
  if (c1 < 0) c0 = r0 = 0, c1 = nx - 1, r1 = nrows - 1;
  const int merge = std::max(1, (std::max(c1 - c0, r1 - r0) + 1 + 119) / 120);
  const int w = (c1 - c0) / merge + 1, h = (r1 - r0) / merge + 1;
  std::vector<double> cell(static_cast<size_t>(w) * h, 0), cell_usable(cell.size(), 0);
  for (int j = r0; j <= r1; ++j)
    for (int i = c0; i <= c1; ++i) {
      const size_t at = static_cast<size_t>((j - r0) / merge) * w + (i - c0) / merge;
      cell[at] += counts[static_cast<size_t>(j) * nx + i];
      cell_usable[at] += usable[static_cast<size_t>(j) * nx + i];
    }
  const double peak = *std::max_element(cell.begin(), cell.end());
  const double px = std::max(2.0, std::floor(480.0 / std::max(w, h)));
  const std::string title = fmt::format("{} view (x, {}): tool-point samples per cell, {:.0f} mm cells, {} samples",
                                        top ? "top" : "side", top ? "y" : "z", merge * r.voxel * 1000, r.samples);
  // Wide enough for the title and the legend's longest entry.
  const double left = 60, topm = 40, H = topm + h * px + 50;
  const double W = std::max({left + w * px + 150, left + w * px + 14 + 18 + text_width("IK target, above floor", 12) + 8,
                             left + text_width(title, 14) + 8});
  const double m_per_cell = merge * r.voxel;
  const double x_min = r.origin[0] + c0 * r.voxel, row_min = r.origin[row_axis] + r0 * r.voxel;
  // World (x, row coordinate) to pixels; rows grow upwards.
  auto X = [&](double x) { return left + (x - x_min) / m_per_cell * px; };
  auto Y = [&](double v) { return topm + h * px - (v - row_min) / m_per_cell * px; };
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n",
      W, H, W, H);
  s += fmt::format("<rect width=\"{:.0f}\" height=\"{:.0f}\" fill=\"white\"/>\n", W, H);
  s += fmt::format("<text x=\"{}\" y=\"20\" font-size=\"14\">{}</text>\n", left, escape(title));
  s += "<g class=\"data\">\n";  // the heat map's cells (the lesson report's figure check counts them)
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const double c = cell[static_cast<size_t>(j) * w + i];
      if (c <= 0) continue;
      const double t = std::log1p(c) / std::log1p(peak);
      s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\"/>\n",
                       left + i * px, topm + (h - 1 - j) * px, px, px, ramp(t));
    }
  s += "</g>\n";
  if (r.usable_checked) {  // usable cells: a light overlay
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        if (cell_usable[static_cast<size_t>(j) * w + i] > 0)
          s += fmt::format(
              "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"#ffffff\" "
              "stroke-opacity=\"0.55\" stroke-width=\"0.6\"/>\n",
              left + i * px, topm + (h - 1 - j) * px, px, px);
  }
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"#444\"/>\n",
                   left, topm, w * px, h * px);
  // The floor (side view) and the base.
  if (!top) {
    const double fy = Y(r.floor_z);
    s += fmt::format("<line x1=\"{}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#8b4513\" stroke-width=\"2\"/>\n",
                     left, fy, left + w * px, fy);
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#8b4513\">floor z = {:.3f} m</text>\n", left + 4, fy - 4,
                     r.floor_z);
    s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#888\" stroke=\"black\"/>\n",
                     X(r.base_W[0]) - 0.02 / m_per_cell * px, Y(r.base_W[2]), 0.04 / m_per_cell * px,
                     std::max(1.0, Y(r.floor_z) - Y(r.base_W[2])));
  } else {
    s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"#888\" stroke=\"black\"/>\n",
                     X(r.base_W[0]), Y(r.base_W[1]), std::max(3.0, 0.02 / m_per_cell * px));
  }
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">base</text>\n",
                   X(r.base_W[0]) + 6, (top ? Y(r.base_W[1]) : Y(r.base_W[2])) - 6);
  // The lesson's IK targets.
  for (size_t k = 0; k < r.targets.size(); ++k) {
    const Vec3& t = r.targets[k];
    s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"2.5\" fill=\"{}\" stroke=\"black\" stroke-width=\"0.4\"/>\n",
                     X(t[0]), Y(t[row_axis]), r.target_below_floor[k] ? "#e41a1c" : "#ffffff");
  }
  // Axes: ticks every 0.1 m.
  for (double v = std::ceil(x_min * 10) / 10; v <= x_min + w * m_per_cell + 1e-9; v += 0.1)
    s += fmt::format("<text class=\"tick\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:.1f}</text>\n", X(v), topm + h * px + 16, v);
  for (double v = std::ceil(row_min * 10) / 10; v <= row_min + h * m_per_cell + 1e-9; v += 0.1)
    s += fmt::format("<text class=\"tick\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{:.1f}</text>\n", left - 4, Y(v) + 4, v);
  s += fmt::format("<text class=\"axis-title\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">x, m</text>\n", left + w * px / 2,
                   topm + h * px + 34);
  s += fmt::format("<text class=\"axis-title\" x=\"14\" y=\"{:.1f}\" transform=\"rotate(-90 14 {:.1f})\" text-anchor=\"middle\">{}, m</text>\n",
                   topm + h * px / 2, topm + h * px / 2, top ? "y" : "z");
  // Legend.
  const double lx = left + w * px + 14;
  for (int k = 0; k < 5; ++k)
    s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"14\" height=\"14\" fill=\"{}\"/>\n", lx, topm + k * 16,
                     ramp(1 - k / 4.0));
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{:.0f} samples</text>\n", lx + 18, topm + 11, peak);
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">1 (log scale)</text>\n", lx + 18, topm + 4 * 16 + 11);
  double ly = topm + 5 * 16 + 14;
  if (r.usable_checked) {
    s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"14\" height=\"14\" fill=\"#3b528b\" stroke=\"white\"/>\n", lx, ly);
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">usable</text>\n", lx + 18, ly + 11);
    ly += 20;
  }
  s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"#ffffff\" stroke=\"black\"/>\n", lx + 7, ly + 7);
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">IK target, above floor</text>\n", lx + 18, ly + 11);
  ly += 18;
  s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"#e41a1c\" stroke=\"black\"/>\n", lx + 7, ly + 7);
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">below floor</text>\n", lx + 18, ly + 11);
  s += "</svg>\n";
  return s;
}

}  // namespace

std::string workspace_top(const experiments::WorkspaceResult& r) { return heat_map(r, true); }
std::string workspace_side(const experiments::WorkspaceResult& r) { return heat_map(r, false); }

}  // namespace armkin::svg
