#include "armkin/mjcf_write.hpp"

#include <tinyxml2.h>

#include <cmath>
#include <cstdio>

#include "armkin/error.hpp"
#include "armkin/text.hpp"

namespace armkin {

namespace {

using tinyxml2::XMLElement;

std::string num(double v) { return v == 0 ? "0" : format_g(v, 17); }  // also turns -0 into 0

std::string vec(const Vec3& v) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }
std::string quat(const Quat& q) { return num(q[0]) + " " + num(q[1]) + " " + num(q[2]) + " " + num(q[3]); }

Quat quat_from_matrix(const Mat3& R) {
  const Vec3 w = rotvec_from_matrix(R);
  const double angle = norm(w);
  if (angle == 0) return {1, 0, 0, 0};
  return axis_angle_quat(Vec3{w[0] / angle, w[1] / angle, w[2] / angle}, angle);
}

// XML comment text: "--" may not appear in a comment (a model file a--b.urdf made the file
// ill-formed), so a space goes between two dashes; a newline becomes a space.
std::string comment_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '-' && !out.empty() && out.back() == '-') out += ' ';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out;
}

}  // namespace

std::string write_calibrated_mjcf(const Chain& nominal, const KinematicParams& values, const std::string& model_name) {
  const Chain chain = with_body_params(nominal, values);
  const Transform base = effective_base(nominal, values);
  const Transform tool = effective_tool(values);
  // tinyxml2 builds the document and prints it (escaping names as attribute text).
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewComment((" armkin calibrate: the calibrated chain of " + comment_text(model_name) +
                                     " (kinematics only: no geoms, placeholder inertia) ").c_str()));
  XMLElement* mujoco = doc.NewElement("mujoco");
  doc.InsertEndChild(mujoco);
  mujoco->SetAttribute("model", (model_name + " calibrated").c_str());
  mujoco->InsertNewChildElement("compiler")->SetAttribute("angle", "radian");
  XMLElement* parent = mujoco->InsertNewChildElement("worldbody");
  const auto set = [](XMLElement* e, const char* name, const std::string& value) { e->SetAttribute(name, value.c_str()); };
  for (size_t b = 0; b < chain.bodies().size(); ++b) {
    const ChainBody& body = chain.bodies()[b];
    Transform X{quat_to_matrix(body.quat), body.pos};
    Quat q = body.quat;
    if (b == 0) {  // the fitted base in front of the whole chain
      X = compose(base, X);
      q = quat_multiply(quat_from_matrix(base.R), body.quat);
    }
    XMLElement* e = parent->InsertNewChildElement("body");
    if (!body.name.empty()) set(e, "name", body.name);
    set(e, "pos", vec(X.p));
    set(e, "quat", quat(q));
    XMLElement* inertial = e->InsertNewChildElement("inertial");
    set(inertial, "pos", "0 0 0");
    set(inertial, "mass", "0.001");
    set(inertial, "diaginertia", "1e-07 1e-07 1e-07");
    for (int j = body.joint_begin; j < body.joint_end; ++j) {
      const ChainJoint& jt = chain.joints()[j];
      Vec3 axis = jt.axis;
      double ref = jt.qpos0;
      if (jt.coord >= 0) {
        const int sign = values.sign[jt.coord];
        const double offset = values.offset[jt.coord];
        if (sign != 1 && sign != -1) throw InputError("joint '" + jt.name + "' has sign " + std::to_string(sign) + "; it must be +1 or -1");
        // The model turns by sign * q + offset - qpos0; MuJoCo turns by q - ref about the written axis.
        if (sign == 1) {
          ref = jt.qpos0 - offset;
        } else {
          axis = {-axis[0], -axis[1], -axis[2]};
          ref = offset - jt.qpos0;
        }
      }
      XMLElement* joint = e->InsertNewChildElement("joint");
      set(joint, "name", jt.name);
      set(joint, "type", jt.type == JointType::kSlide ? "slide" : "hinge");
      set(joint, "axis", vec(axis));
      set(joint, "pos", vec(jt.pos));
      set(joint, "ref", num(ref));
      set(joint, "limited", jt.limited ? "true" : "false");
      if (jt.limited) set(joint, "range", num(jt.lower) + " " + num(jt.upper));
    }
    parent = e;
  }
  // The end frame with the fitted tool transform.
  Transform X_site{Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1}, Vec3{0, 0, 0}};
  Quat q_site{1, 0, 0, 0};
  std::string site_name = kCalibratedToolSite;
  if (chain.end().kind == EndKind::kSite) {
    X_site = Transform{quat_to_matrix(chain.end().quat), chain.end().pos};
    q_site = chain.end().quat;
    site_name = chain.end().name;
  }
  const Transform X_tool = compose(X_site, tool);
  const Quat q_tool = quat_multiply(q_site, quat_from_matrix(tool.R));
  XMLElement* site = parent->InsertNewChildElement("site");
  set(site, "name", site_name);
  set(site, "pos", vec(X_tool.p));
  set(site, "quat", quat(q_tool));
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace armkin
