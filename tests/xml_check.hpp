// A small XML well-formedness checker for the SVG tests: balanced and properly nested tags,
// quoted attributes, no duplicate attribute, only the predefined or numeric entities, a single
// root. It also lists the elements it saw, so tests can look for axis titles and data marks.
// With xmllint on the PATH (Debian's libxml2-utils), xmllint_ok() adds a second opinion.
#pragma once

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace armkin::test {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::string text;  // character data directly inside, entities left as written
  int depth = 0;
};

struct XmlDoc {
  std::string error;  // "" when well-formed
  std::vector<XmlElement> elements;  // in document order
  bool ok() const { return error.empty(); }
  int count(const std::string& name) const {
    int n = 0;
    for (const auto& e : elements) n += e.name == name;
    return n;
  }
  // Elements whose class attribute contains cls as a word.
  std::vector<const XmlElement*> with_class(const std::string& cls) const {
    std::vector<const XmlElement*> out;
    for (const auto& e : elements) {
      auto it = e.attrs.find("class");
      if (it == e.attrs.end()) continue;
      const std::string c = " " + it->second + " ";
      if (c.find(" " + cls + " ") != std::string::npos) out.push_back(&e);
    }
    return out;
  }
};

inline XmlDoc parse_xml(const std::string& s) {
  XmlDoc doc;
  size_t i = 0;
  std::vector<size_t> open;  // indices into elements
  bool root_seen = false;
  auto fail = [&](const std::string& what) {
    doc.error = what + " at offset " + std::to_string(i);
    return doc;
  };
  auto name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' || c == '.' ||
           static_cast<unsigned char>(c) >= 0x80;
  };
  auto check_entities = [&](const std::string& text) -> bool {
    for (size_t k = 0; k < text.size(); ++k) {
      if (text[k] != '&') continue;
      const size_t semi = text.find(';', k);
      if (semi == std::string::npos) return false;
      const std::string ent = text.substr(k + 1, semi - k - 1);
      if (ent == "amp" || ent == "lt" || ent == "gt" || ent == "quot" || ent == "apos") continue;
      if (ent.size() >= 2 && ent[0] == '#') {
        const bool hex = ent[1] == 'x';
        const std::string digits = ent.substr(hex ? 2 : 1);
        if (digits.empty()) return false;
        for (char c : digits)
          if (!(hex ? std::isxdigit(static_cast<unsigned char>(c)) : std::isdigit(static_cast<unsigned char>(c))))
            return false;
        continue;
      }
      return false;
    }
    return true;
  };
  while (i < s.size()) {
    if (s[i] != '<') {
      const size_t next = s.find('<', i);
      const std::string text = s.substr(i, next == std::string::npos ? std::string::npos : next - i);
      if (!check_entities(text)) return fail("bad entity in text");
      if (open.empty() && text.find_first_not_of(" \t\r\n") != std::string::npos)
        return fail("text outside the root element");
      if (!open.empty()) doc.elements[open.back()].text += text;
      if (next == std::string::npos) break;
      i = next;
      continue;
    }
    if (s.compare(i, 4, "<!--") == 0) {
      const size_t end = s.find("-->", i + 4);
      if (end == std::string::npos) return fail("unterminated comment");
      i = end + 3;
      continue;
    }
    if (s.compare(i, 2, "<?") == 0) {
      const size_t end = s.find("?>", i + 2);
      if (end == std::string::npos) return fail("unterminated processing instruction");
      i = end + 2;
      continue;
    }
    if (s.compare(i, 2, "<!") == 0) return fail("unexpected declaration");
    if (s.compare(i, 2, "</") == 0) {
      size_t k = i + 2;
      while (k < s.size() && name_char(s[k])) ++k;
      const std::string name = s.substr(i + 2, k - i - 2);
      while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
      if (k >= s.size() || s[k] != '>') return fail("bad end tag");
      if (open.empty() || doc.elements[open.back()].name != name) return fail("mismatched end tag </" + name + ">");
      open.pop_back();
      i = k + 1;
      continue;
    }
    // A start tag.
    size_t k = i + 1;
    while (k < s.size() && name_char(s[k])) ++k;
    XmlElement e;
    e.name = s.substr(i + 1, k - i - 1);
    e.depth = static_cast<int>(open.size());
    if (e.name.empty()) return fail("empty tag name");
    if (open.empty() && root_seen) return fail("a second root element");
    bool self_closing = false;
    for (;;) {
      while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
      if (k >= s.size()) return fail("unterminated tag");
      if (s[k] == '>') {
        ++k;
        break;
      }
      if (s.compare(k, 2, "/>") == 0) {
        k += 2;
        self_closing = true;
        break;
      }
      const size_t a0 = k;
      while (k < s.size() && name_char(s[k])) ++k;
      const std::string attr = s.substr(a0, k - a0);
      if (attr.empty()) return fail("bad attribute in <" + e.name + ">");
      while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
      if (k >= s.size() || s[k] != '=') return fail("attribute without value in <" + e.name + ">");
      ++k;
      while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
      if (k >= s.size() || (s[k] != '"' && s[k] != '\'')) return fail("unquoted attribute in <" + e.name + ">");
      const char q = s[k];
      const size_t end = s.find(q, k + 1);
      if (end == std::string::npos) return fail("unterminated attribute value");
      const std::string value = s.substr(k + 1, end - k - 1);
      if (value.find('<') != std::string::npos || !check_entities(value))
        return fail("bad character in attribute " + attr);
      if (!e.attrs.emplace(attr, value).second) return fail("duplicate attribute " + attr);
      k = end + 1;
    }
    root_seen = true;
    doc.elements.push_back(e);
    if (!self_closing) open.push_back(doc.elements.size() - 1);
    i = k;
  }
  if (!open.empty()) {
    i = s.size();
    return fail("unclosed <" + doc.elements[open.back()].name + ">");
  }
  if (!root_seen) return fail("no root element");
  return doc;
}

// True when xmllint is not installed (nothing to ask) or when it accepts the file.
inline bool xmllint_ok(const std::string& path, std::string* why = nullptr) {
  if (std::system("command -v xmllint >/dev/null 2>&1") != 0) return true;
  const std::string cmd = "xmllint --noout '" + path + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0 && why) *why = "xmllint rejected " + path;
  return rc == 0;
}

}  // namespace armkin::test
