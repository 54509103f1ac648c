// The model fuzzer's input: a recipe, one element a line, turned into a structurally valid MJCF.
//   b PARENT X Y Z [q W X Y Z | e A B C | a X Y Z ANGLE]   a body (numbered from 1; 0 is the world)
//   j TYPE AX AY AZ PX PY PZ LOWER UPPER REF LIMITED        a joint on the last body (hinge, slide,
//                                                           ball or free: the first letter counts)
//   s X Y Z [q ... | e ... | a ...]                         the site 'tip' on the last body
//   r COUNT                                                 a <replicate count> around the last body
//                                                           (up to 3 each, nested: the size bound)
// Numbers are copied into the XML as written (so "nan", "inf", "1e999", "-0" reach MuJoCo's
// parser); characters that could break the XML are dropped. Sizes are bounded so that one input
// stays fast: at most 24 bodies, 3 joints each.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace armkin::fuzz {

struct Orientation {
  char kind = 0;  // 0: none, 'q' quat, 'e' euler, 'a' axisangle
  std::vector<std::string> v;
};

struct RecipeJoint {
  std::string type = "hinge";
  std::string axis[3] = {"0", "0", "1"}, pos[3] = {"0", "0", "0"};
  std::string lower = "-1", upper = "1", ref = "0";
  bool limited = false;
};

struct RecipeBody {
  int parent = 0;
  std::string pos[3] = {"0", "0", "0"};
  Orientation rot;
  std::vector<RecipeJoint> joints;
  std::vector<std::string> replicate;  // counts, outermost first
};

struct Recipe {
  std::vector<RecipeBody> bodies;
  bool has_site = false;
  int site_body = 0;
  std::string site_pos[3] = {"0", "0", "0"};
  Orientation site_rot;
  std::string last_body_name() const { return "b" + std::to_string(bodies.size()); }
  bool replicates() const {
    for (const auto& b : bodies)
      if (!b.replicate.empty()) return true;
    return false;
  }
};

inline std::string number_token(const std::string& t) {
  std::string out;
  for (char c : t)
    if ((c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '.' || c == '+' ||
        c == '-')
      out += c;
  if (out.size() > 32) out.resize(32);
  return out.empty() ? "0" : out;
}

inline Orientation read_orientation(std::istringstream& in) {
  Orientation o;
  std::string k;
  if (!(in >> k) || k.empty()) return o;
  const int n = k[0] == 'q' || k[0] == 'a' ? 4 : k[0] == 'e' ? 3 : 0;
  if (n == 0) return o;
  o.kind = k[0];
  for (int i = 0; i < n; ++i) {
    std::string t;
    in >> t;
    o.v.push_back(number_token(t));
  }
  return o;
}

inline Recipe parse_recipe(const std::string& text) {
  Recipe r;
  std::istringstream lines(text);
  std::string line;
  int count = 0;
  while (std::getline(lines, line) && ++count <= 200) {
    std::istringstream in(line);
    std::string tag;
    if (!(in >> tag) || tag.empty()) continue;
    std::string t;
    if (tag[0] == 'b' && r.bodies.size() < 24) {
      RecipeBody b;
      long p = 0;
      if (in >> t) p = std::strtol(t.c_str(), nullptr, 10);
      const long n = static_cast<long>(r.bodies.size()) + 1;
      b.parent = static_cast<int>(((p % n) + n) % n);
      for (auto& s : b.pos) s = (in >> t) ? number_token(t) : "0";
      b.rot = read_orientation(in);
      r.bodies.push_back(std::move(b));
    } else if (tag[0] == 'j' && !r.bodies.empty() && r.bodies.back().joints.size() < 3) {
      RecipeJoint j;
      in >> t;
      const char c = t.empty() ? 'h' : t[0];
      j.type = c == 's' ? "slide" : c == 'b' ? "ball" : c == 'f' ? "free" : "hinge";
      for (auto& s : j.axis) s = (in >> t) ? number_token(t) : "0";
      for (auto& s : j.pos) s = (in >> t) ? number_token(t) : "0";
      j.lower = (in >> t) ? number_token(t) : "-1";
      j.upper = (in >> t) ? number_token(t) : "1";
      j.ref = (in >> t) ? number_token(t) : "0";
      j.limited = (in >> t) && !t.empty() && t[0] != '0';
      r.bodies.back().joints.push_back(j);
    } else if (tag[0] == 'r' && !r.bodies.empty() && r.bodies.back().replicate.size() < 3) {
      r.bodies.back().replicate.push_back((in >> t) ? number_token(t) : "2");
    } else if (tag[0] == 's' && !r.bodies.empty() && !r.has_site) {
      r.has_site = true;
      r.site_body = static_cast<int>(r.bodies.size());
      for (auto& s : r.site_pos) s = (in >> t) ? number_token(t) : "0";
      r.site_rot = read_orientation(in);
    }
  }
  return r;
}

inline std::string orientation_attr(const Orientation& o) {
  if (!o.kind) return "";
  std::string s = o.kind == 'q' ? " quat=\"" : o.kind == 'e' ? " euler=\"" : " axisangle=\"";
  for (size_t i = 0; i < o.v.size(); ++i) s += (i ? " " : "") + o.v[i];
  return s + "\"";
}

inline void body_xml(const Recipe& r, int id, int depth, std::string& out) {
  const RecipeBody& b = r.bodies[id - 1];
  const std::string pad(2 * depth, ' ');
  for (const auto& count : b.replicate) out += pad + "<replicate count=\"" + count + "\" offset=\"0.01 0 0\">\n";
  out += pad + "<body name=\"b" + std::to_string(id) + "\" pos=\"" + b.pos[0] + " " + b.pos[1] + " " + b.pos[2] +
         "\"" + orientation_attr(b.rot) + ">\n";
  int k = 0;
  for (const auto& j : b.joints) {
    out += pad + "  <joint name=\"j" + std::to_string(id) + "_" + std::to_string(k++) + "\" type=\"" + j.type +
           "\" axis=\"" + j.axis[0] + " " + j.axis[1] + " " + j.axis[2] + "\" pos=\"" + j.pos[0] + " " + j.pos[1] +
           " " + j.pos[2] + "\" range=\"" + j.lower + " " + j.upper + "\" ref=\"" + j.ref + "\" limited=\"" +
           (j.limited ? "true" : "false") + "\"/>\n";
  }
  out += pad + "  <geom type=\"sphere\" size=\"0.01\" mass=\"0.1\"/>\n";
  if (r.has_site && r.site_body == id)
    out += pad + "  <site name=\"tip\" pos=\"" + r.site_pos[0] + " " + r.site_pos[1] + " " + r.site_pos[2] + "\"" +
           orientation_attr(r.site_rot) + "/>\n";
  for (int c = 1; c <= static_cast<int>(r.bodies.size()); ++c)
    if (r.bodies[c - 1].parent == id && c != id) body_xml(r, c, depth + 1, out);
  out += pad + "</body>\n";
  for (size_t k = 0; k < b.replicate.size(); ++k) out += pad + "</replicate>\n";
}

inline std::string to_mjcf(const Recipe& r) {
  std::string out = "<mujoco model=\"fuzz\">\n  <compiler angle=\"radian\"/>\n  <worldbody>\n";
  for (int c = 1; c <= static_cast<int>(r.bodies.size()); ++c)
    if (r.bodies[c - 1].parent == 0) body_xml(r, c, 2, out);
  out += "  </worldbody>\n</mujoco>\n";
  return out;
}

}  // namespace armkin::fuzz
