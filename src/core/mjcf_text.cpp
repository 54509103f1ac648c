// The kinematic numbers of an MJCF file as written (see armkin/mjcf_text.hpp), read from the
// model-I/O layer's document (model_xml.hpp); nothing here includes MuJoCo.
#include "armkin/mjcf_text.hpp"

#include <tinyxml2.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <type_traits>

#include "armkin/error.hpp"
#include "model_xml.hpp"

namespace armkin {

namespace {

using tinyxml2::XMLElement;

constexpr double kPi = 3.14159265358979323846;

// "body 'upper_arm'", "joint #3", "site 'tip'": how an error names an element.
std::string describe(const XMLElement* e) {
  const char* name = e->Attribute("name");
  return std::string(e->Name()) + (name ? " '" + std::string(name) + "'" : " (unnamed, line " +
                                                                             std::to_string(e->GetLineNum()) + ")");
}

[[noreturn]] void refuse(const XMLElement* e, const std::string& attribute, const std::string& instead) {
  throw InputError(describe(e) + " sets its frame with '" + attribute +
                   "', which is not read from the text (" + instead + ")");
}

// Exactly n whitespace-separated numbers in text, the value of attribute on e (or inherited by it).
std::vector<double> parse_list(const XMLElement* e, const char* attribute, const char* text, size_t n) {
  std::vector<double> out;
  for (const char* p = text;;) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    if (*p == '\0') break;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(p, &end);
    if (end == p || !std::isfinite(v))
      throw InputError(describe(e) + " attribute '" + attribute + "' is not a list of " +
                       std::to_string(n) + " numbers: '" + text + "'");
    out.push_back(v);
    p = end;
  }
  if (out.size() != n)
    throw InputError(describe(e) + " attribute '" + attribute + "' needs " +
                     std::to_string(n) + " numbers, got " + std::to_string(out.size()) + ": '" + text + "'");
  return out;
}

std::vector<double> numbers(const XMLElement* e, const char* attribute, size_t n) {
  return parse_list(e, attribute, e->Attribute(attribute), n);
}

// MuJoCo's compiler normalises quaternions and joint axes by dividing each entry by the norm.
void normalise(double* v, int n, const XMLElement* e, const char* attribute) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += v[i] * v[i];
  const double norm = std::sqrt(s);
  if (!(norm > 1e-14))
    throw InputError(describe(e) + " attribute '" + attribute + "' has zero length");
  for (int i = 0; i < n; ++i) v[i] /= norm;
}

// Attributes a default class sets on joints and sites, with the classes' inheritance resolved.
struct Defaults {
  std::map<std::string, std::map<std::string, std::string>> joint, site;
};

const std::set<std::string> kJointFrame{"pos", "axis", "ref"};
const std::set<std::string> kSiteFrame{"pos", "quat", "euler", "axisangle", "xyaxes", "zaxis", "fromto"};

void read_default(const XMLElement* d, const std::string& parent, Defaults& out, bool top) {
  const char* cls = d->Attribute("class");
  const std::string name = cls ? cls : (top ? "main" : "");
  if (name.empty()) throw InputError("a nested <default> has no class (line " +
                                     std::to_string(d->GetLineNum()) + ")");
  out.joint[name] = parent.empty() ? std::map<std::string, std::string>{} : out.joint[parent];
  out.site[name] = parent.empty() ? std::map<std::string, std::string>{} : out.site[parent];
  for (const XMLElement* c = d->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const bool joint = std::strcmp(c->Name(), "joint") == 0;
    const bool site = std::strcmp(c->Name(), "site") == 0;
    if (joint || site) {
      for (const tinyxml2::XMLAttribute* a = c->FirstAttribute(); a; a = a->Next()) {
        if ((joint ? kJointFrame : kSiteFrame).count(a->Name()))
          throw InputError("default class '" + name + "' sets " + c->Name() + " '" + a->Name() +
                           "', which is not read from the text (set it on each " + c->Name() + ")");
        (joint ? out.joint : out.site)[name][a->Name()] = a->Value();
      }
    } else if (std::strcmp(c->Name(), "default") == 0) {
      read_default(c, name, out, false);
    }
  }
}

struct Reader {
  KinematicArrays a;
  Defaults defaults;
  bool degree = true;       // compiler angle: MuJoCo's default is degrees
  bool autolimits = false;  // MuJoCo 2.x's default; 3.x makes it true (files set it explicitly)

  // An attribute of e, else of its class (class, else the nearest childclass, else "main").
  const char* attr(const XMLElement* e, const char* name, const std::string& cls,
                   const std::map<std::string, std::map<std::string, std::string>>& table) const {
    if (const char* v = e->Attribute(name)) return v;
    const char* own = e->Attribute("class");
    const std::string c = own ? own : cls;
    auto it = table.find(c);
    if (it == table.end()) {
      if (own) throw InputError(describe(e) + " names an unknown default class '" + c + "'");
      return nullptr;
    }
    auto v = it->second.find(name);
    return v == it->second.end() ? nullptr : v->second.c_str();
  }

  void check_frame_alternatives(const XMLElement* e) const {
    if (e->Attribute("axisangle") && degree)
      throw InputError(describe(e) +
                       " uses 'axisangle' under compiler angle=\"degree\", which is not read from the text (give 'quat')");
    for (const char* alt : {"euler", "axisangle", "xyaxes", "zaxis", "fromto"})
      if (e->Attribute(alt)) refuse(e, alt, "give 'quat'");
  }

  void read_pos_quat(const XMLElement* e, std::vector<double>& pos, std::vector<double>& quat) {
    check_frame_alternatives(e);
    std::vector<double> p{0, 0, 0}, q{1, 0, 0, 0};
    if (e->Attribute("pos")) p = numbers(e, "pos", 3);
    if (e->Attribute("quat")) q = numbers(e, "quat", 4);
    normalise(q.data(), 4, e, "quat");
    pos.insert(pos.end(), p.begin(), p.end());
    quat.insert(quat.end(), q.begin(), q.end());
  }

  void add_joint(const XMLElement* j, int body, const std::string& cls) {
    std::string type = "hinge";
    if (std::strcmp(j->Name(), "freejoint") == 0) {
      type = "free";
    } else if (const char* t = attr(j, "type", cls, defaults.joint)) {
      type = t;
    }
    int code = 0;
    if (type == "free") code = 0;
    else if (type == "ball") code = 1;
    else if (type == "slide") code = 2;
    else if (type == "hinge") code = 3;
    else throw InputError(describe(j) + " has an unknown type '" + type + "'");
    const char* name = j->Attribute("name");
    a.jnt_names.push_back(name ? name : "");
    a.jnt_type.push_back(code);
    a.jnt_bodyid.push_back(body);
    a.jnt_qposadr.push_back(a.nq);
    a.jnt_dofadr.push_back(a.nv);
    const int nq = code == 0 ? 7 : code == 1 ? 4 : 1;
    const int nv = code == 0 ? 6 : code == 1 ? 3 : 1;
    std::vector<double> axis{0, 0, 1}, pos{0, 0, 0};
    if (code != 0) {
      for (const char* alt : {"euler", "quat", "axisangle", "xyaxes", "zaxis", "fromto"})
        if (j->Attribute(alt)) refuse(j, alt, "a joint's frame is its axis and pos");
      if (j->Attribute("axis")) axis = numbers(j, "axis", 3);
      if (j->Attribute("pos")) pos = numbers(j, "pos", 3);
    }
    normalise(axis.data(), 3, j, "axis");
    a.jnt_axis.insert(a.jnt_axis.end(), axis.begin(), axis.end());
    a.jnt_pos.insert(a.jnt_pos.end(), pos.begin(), pos.end());
    // Angles are in degrees under compiler angle="degree"; MuJoCo converts them by pi/180.
    const double unit = (code == 3 || code == 1) && degree ? kPi / 180 : 1.0;
    std::vector<double> range{0, 0};
    const char* range_text = attr(j, "range", cls, defaults.joint);
    if (range_text) {
      range = parse_list(j, "range", range_text, 2);
      for (double& r : range) r *= unit;
    }
    a.jnt_range.insert(a.jnt_range.end(), range.begin(), range.end());
    const char* limited = attr(j, "limited", cls, defaults.joint);
    const std::string lim = limited ? limited : "auto";
    a.jnt_limited.push_back(lim == "true" || (lim == "auto" && autolimits && range_text != nullptr));
    // qpos0: the identity quaternion for a ball joint, ref for hinges and slides.
    // A free joint's qpos0 is its body's frame as given (the body was read just before).
    if (code == 0) {
      a.qpos0.insert(a.qpos0.end(), a.body_pos.begin() + 3 * body, a.body_pos.begin() + 3 * body + 3);
      a.qpos0.insert(a.qpos0.end(), a.body_quat.begin() + 4 * body, a.body_quat.begin() + 4 * body + 4);
    }
    if (code == 1) a.qpos0.insert(a.qpos0.end(), {1, 0, 0, 0});
    if (code >= 2) {
      double ref = 0;
      if (j->Attribute("ref")) ref = numbers(j, "ref", 1)[0] * unit;
      a.qpos0.push_back(ref);
    }
    a.nq += nq;
    a.nv += nv;
    ++a.njnt;
  }

  void add_site(const XMLElement* s, int body) {
    const char* name = s->Attribute("name");
    a.site_names.push_back(name ? name : "");
    a.site_bodyid.push_back(body);
    read_pos_quat(s, a.site_pos, a.site_quat);
    ++a.nsite;
  }

  // A body's own joints and sites (MuJoCo lists each body's objects together, bodies in
  // depth-first order), then its child bodies.
  void add_body(const XMLElement* b, int parent, const std::string& parent_class) {
    const int id = a.nbody++;
    const char* name = b->Attribute("name");
    a.body_names.push_back(name ? name : "");
    a.body_parentid.push_back(parent);
    read_pos_quat(b, a.body_pos, a.body_quat);
    visit_children(b, id, child_class(b, parent_class));
  }

  static std::string child_class(const XMLElement* b, const std::string& inherited) {
    const char* c = b->Attribute("childclass");
    return c ? c : inherited;
  }

  void visit_children(const XMLElement* b, int id, const std::string& cls) {
    const int first_joint = a.njnt;
    for (const XMLElement* c = b->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "joint" || tag == "freejoint") add_joint(c, id, cls);
      else if (tag == "site") add_site(c, id);
      else if (tag == "frame" || tag == "replicate" || tag == "composite" || tag == "flexcomp" || tag == "attach")
        throw InputError("<" + tag + "> (line " + std::to_string(c->GetLineNum()) +
                         ") places bodies or frames in a way that is not read from the text");
    }
    a.body_jntnum.push_back(a.njnt - first_joint);
    a.body_jntadr.push_back(a.njnt > first_joint ? first_joint : -1);
    for (const XMLElement* c = b->FirstChildElement("body"); c; c = c->NextSiblingElement("body"))
      add_body(c, id, cls);
  }
};

bool is_true(const char* v) { return v && std::strcmp(v, "true") == 0; }

}  // namespace

KinematicArrays read_mjcf_text(const std::string& model_path) { return read_mjcf_text(read_model_file(model_path)); }

KinematicArrays read_mjcf_text(const ModelFile& file) {
  if (file.format() != ModelFormat::kMjcf) throw InputError(file.path() + " has no <mujoco> root element");
  const XMLElement* root = xml::document(file).RootElement();

  Reader r;
  for (const XMLElement* c = root->FirstChildElement("compiler"); c; c = c->NextSiblingElement("compiler")) {
    if (const char* angle = c->Attribute("angle")) {
      if (std::strcmp(angle, "radian") == 0) r.degree = false;
      else if (std::strcmp(angle, "degree") == 0) r.degree = true;
      else throw InputError(std::string("compiler angle '") + angle + "'; angles: radian, degree");
    }
    if (const char* al = c->Attribute("autolimits")) r.autolimits = std::strcmp(al, "true") == 0;
    if (const char* co = c->Attribute("coordinate"); co && std::strcmp(co, "local") != 0)
      throw InputError(std::string("compiler coordinate=\"") + co +
                       "\" is not read from the text (only local frames)");
    if (is_true(c->Attribute("fusestatic")))
      throw InputError("compiler fusestatic=\"true\" merges bodies, which the text does not show");
  }
  for (const XMLElement* d = root->FirstChildElement("default"); d; d = d->NextSiblingElement("default"))
    read_default(d, "", r.defaults, true);

  // The world: body 0, its own parent, no joints; its sites come first.
  r.a.nbody = 1;
  r.a.body_names.push_back("world");
  r.a.body_parentid.push_back(0);
  r.a.body_pos.insert(r.a.body_pos.end(), {0, 0, 0});
  r.a.body_quat.insert(r.a.body_quat.end(), {1, 0, 0, 0});
  r.a.body_jntadr.push_back(-1);
  r.a.body_jntnum.push_back(0);
  // Every <worldbody> section in order: first the world's own sites, then the bodies.
  for (const XMLElement* w = root->FirstChildElement("worldbody"); w; w = w->NextSiblingElement("worldbody"))
    for (const XMLElement* c = w->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "site") r.add_site(c, 0);
      if (tag == "joint" || tag == "freejoint")
        throw InputError(describe(c) + " sits on the world body");
      if (tag == "frame" || tag == "replicate" || tag == "composite" || tag == "flexcomp" || tag == "attach")
        throw InputError("<" + tag + "> (line " + std::to_string(c->GetLineNum()) +
                         ") places bodies or frames in a way that is not read from the text");
    }
  for (const XMLElement* w = root->FirstChildElement("worldbody"); w; w = w->NextSiblingElement("worldbody")) {
    const std::string cls = Reader::child_class(w, "main");
    for (const XMLElement* b = w->FirstChildElement("body"); b; b = b->NextSiblingElement("body"))
      r.add_body(b, 0, cls);
  }
  return r.a;
}

namespace {

template <class T>
void same(const std::vector<T>& text, const std::vector<T>& compiled, const char* field) {
  auto show = [](const T& v) {
    if constexpr (std::is_same_v<T, std::string>) return "'" + v + "'";
    else return std::to_string(v);
  };
  if (text.size() != compiled.size())
    throw InputError(std::string("the text gives ") + std::to_string(text.size()) + " " + field +
                     " entries, the compiled model " + std::to_string(compiled.size()));
  for (size_t i = 0; i < text.size(); ++i)
    if (text[i] != compiled[i])
      throw InputError(std::string("") + field + "[" + std::to_string(i) + "] is " + show(text[i]) +
                       " in the text and " + show(compiled[i]) + " in the compiled model");
}

}  // namespace

void check_same_structure(const KinematicArrays& text, const KinematicArrays& compiled) {
  same(text.body_names, compiled.body_names, "body_names");
  same(text.body_parentid, compiled.body_parentid, "body_parentid");
  same(text.body_jntadr, compiled.body_jntadr, "body_jntadr");
  same(text.body_jntnum, compiled.body_jntnum, "body_jntnum");
  same(text.jnt_names, compiled.jnt_names, "jnt_names");
  same(text.jnt_type, compiled.jnt_type, "jnt_type");
  same(text.jnt_bodyid, compiled.jnt_bodyid, "jnt_bodyid");
  same(text.jnt_qposadr, compiled.jnt_qposadr, "jnt_qposadr");
  same(text.jnt_dofadr, compiled.jnt_dofadr, "jnt_dofadr");
  same(text.site_names, compiled.site_names, "site_names");
  same(text.site_bodyid, compiled.site_bodyid, "site_bodyid");
  if (text.nq != compiled.nq || text.nv != compiled.nv)
    throw InputError("the text gives nq " + std::to_string(text.nq) + ", nv " +
                     std::to_string(text.nv) + "; the compiled model nq " + std::to_string(compiled.nq) + ", nv " +
                     std::to_string(compiled.nv));
}

}  // namespace armkin
