// Where each label of an SVG chart lies, by the charts' own width estimate (svg::text_width), and
// the labels that stick out of the chart's box: for svg_test.cpp and the lesson's real figures.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "armkin/experiments/figures/svg.hpp"
#include "xml_check.hpp"

namespace armkin::test {

// The number of characters a text takes once its XML entities are read (&amp; is one).
inline size_t shown_length(const std::string& text) {
  size_t n = 0;
  for (size_t i = 0; i < text.size(); ++i, ++n)
    if (text[i] == '&') i = text.find(';', i);
  return n;
}

// Every <text> line (a <tspan> each, where it has them) whose extent leaves the <svg>'s width x
// height: its width from text_width at its font size, about its anchor; its height the font's
// ascent (0.8 em) above the baseline and descent (0.25 em) below; a rotate(-90 cx cy) turns it on
// end. Each entry names the text and how far out it is.
inline std::vector<std::string> labels_outside(const std::string& svg_text) {
  std::vector<std::string> out;
  // An <svg> element, or a standalone file (with its XML declaration).
  const XmlDoc doc = parse_xml(svg_text.rfind("<?xml", 0) == 0 ? svg_text : svg::as_file(svg_text));
  if (!doc.ok() || doc.elements.empty()) return {"not well-formed: " + doc.error};
  const auto& root = doc.elements.front();
  const double W = std::stod(root.attrs.at("width")), H = std::stod(root.attrs.at("height"));
  auto attr = [](const XmlElement& e, const char* k, const std::string& dflt) {
    const auto it = e.attrs.find(k);
    return it == e.attrs.end() ? dflt : it->second;
  };
  for (size_t i = 0; i < doc.elements.size(); ++i) {
    const XmlElement& t = doc.elements[i];
    if (t.name != "text") continue;
    const double font = std::stod(attr(t, "font-size", attr(root, "font-size", "12")));
    const std::string anchor = attr(t, "text-anchor", "start");
    double x = std::stod(attr(t, "x", "0")), y = std::stod(attr(t, "y", "0"));
    struct Line {
      double x, y;
      std::string text;
    };
    std::vector<Line> lines;
    if (!t.text.empty()) lines.push_back({x, y, t.text});
    for (size_t k = i + 1; k < doc.elements.size() && doc.elements[k].depth > t.depth; ++k) {
      const XmlElement& s = doc.elements[k];
      if (s.name != "tspan") continue;
      x = std::stod(attr(s, "x", std::to_string(x)));
      y += std::stod(attr(s, "dy", "0"));
      lines.push_back({x, y, s.text});
    }
    const std::string transform = attr(t, "transform", "");
    double cx = 0, cy = 0, angle = 0;
    const bool rotated = std::sscanf(transform.c_str(), "rotate(%lf %lf %lf)", &angle, &cx, &cy) == 3;
    for (const auto& l : lines) {
      const double w = svg::text_width(std::string(shown_length(l.text), 'x'), font);
      const double left = anchor == "end" ? l.x - w : anchor == "middle" ? l.x - w / 2 : l.x;
      double x0 = left, x1 = left + w, y0 = l.y - 0.8 * font, y1 = l.y + 0.25 * font;
      if (rotated && (angle == -90 || angle == 90)) {
        // Turned about (cx, cy): the run along x becomes a run along y.
        const double sign = angle == -90 ? -1 : 1;
        const double ax = x0 - cx, bx = x1 - cx, ay = y0 - cy, by = y1 - cy;
        const double ny0 = cy + sign * ax, ny1 = cy + sign * bx, nx0 = cx - sign * ay, nx1 = cx - sign * by;
        x0 = std::min(nx0, nx1), x1 = std::max(nx0, nx1), y0 = std::min(ny0, ny1), y1 = std::max(ny0, ny1);
      }
      if (x0 < 0 || y0 < 0 || x1 > W || y1 > H)
        out.push_back("'" + l.text + "' spans x " + std::to_string(x0) + " to " + std::to_string(x1) + ", y " +
                      std::to_string(y0) + " to " + std::to_string(y1) + " in a " + std::to_string(W) + " x " +
                      std::to_string(H) + " box");
    }
  }
  return out;
}

}  // namespace armkin::test
