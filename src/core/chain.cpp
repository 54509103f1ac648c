#include "armkin/chain.hpp"

#include <algorithm>
#include <string>

#include "armkin/error.hpp"

namespace armkin {

std::string join_names(const std::vector<std::string>& names) {
  if (names.empty()) return "(none)";
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i) out += ", ";
    out += names[i];
  }
  return out;
}

namespace {

const char* joint_type_name(int type) {
  switch (type) {
    case 0: return "free";
    case 1: return "ball";
    case 2: return "slide";
    case 3: return "hinge";
    default: return "unknown";
  }
}

std::vector<std::string> nonempty(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const auto& n : names)
    if (!n.empty()) out.push_back(n);
  return out;
}

int find_name(const std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

Vec3 vec3_at(const std::vector<double>& a, int i) { return {a[3 * i], a[3 * i + 1], a[3 * i + 2]}; }
Quat quat_at(const std::vector<double>& a, int i) {
  return {a[4 * i], a[4 * i + 1], a[4 * i + 2], a[4 * i + 3]};
}

}  // namespace

std::vector<std::string> Chain::coord_names() const {
  std::vector<std::string> out;
  for (int j : coord_joint) out.push_back(joints[j].name);
  return out;
}

int Chain::first_moving_body() const {
  for (int b = 0; b < static_cast<int>(bodies.size()); ++b)
    if (bodies[b].joint_end > bodies[b].joint_begin) return b;
  return static_cast<int>(bodies.size());
}

Offset Chain::offset(int i) const {
  i += first_moving_body();
  if (i < static_cast<int>(bodies.size())) return {bodies[i].name, bodies[i].pos, bodies[i].quat};
  return {end.name, end.pos, end.quat};
}

void Chain::set_offset(int i, const Offset& o) {
  i += first_moving_body();
  if (i < static_cast<int>(bodies.size())) {
    bodies[i].pos = o.pos;
    bodies[i].quat = o.quat;
  } else {
    end.pos = o.pos;
    end.quat = o.quat;
  }
}

Chain extract_chain(const KinematicArrays& m, const ChainSpec& spec) {
  Chain chain;
  int end_body = -1;
  if (!spec.body.empty()) {
    end_body = find_name(m.body_names, spec.body);
    if (end_body < 0)
      throw InputError("unknown body '" + spec.body + "'; bodies: " + join_names(nonempty(m.body_names)));
    if (end_body == 0) throw InputError("body 'world' has no joints above it; pick a body of the arm");
    chain.end = {EndKind::kBody, spec.body, end_body, Vec3{0, 0, 0}, Quat{1, 0, 0, 0}};
  } else {
    const int site = find_name(m.site_names, spec.site);
    if (site < 0)
      throw InputError("unknown site '" + spec.site + "'; sites: " + join_names(nonempty(m.site_names)));
    end_body = m.site_bodyid[site];
    chain.end = {EndKind::kSite, spec.site, site, vec3_at(m.site_pos, site), quat_at(m.site_quat, site)};
  }
  const std::string end_desc =
      std::string(chain.end.kind == EndKind::kSite ? "site '" : "body '") + chain.end.name + "'";

  // Walk from the end body up to the world, then lay the path out parents first.
  std::vector<int> path;
  for (int b = end_body; b != 0; b = m.body_parentid[b]) path.push_back(b);
  std::reverse(path.begin(), path.end());

  for (int b : path) {
    ChainBody body;
    body.name = m.body_names[b];
    body.mj_id = b;
    body.pos = vec3_at(m.body_pos, b);
    body.quat = quat_at(m.body_quat, b);
    body.joint_begin = static_cast<int>(chain.joints.size());
    for (int k = 0; k < m.body_jntnum[b]; ++k) {
      const int j = m.body_jntadr[b] + k;
      const int type = m.jnt_type[j];
      if (type != static_cast<int>(JointType::kHinge) && type != static_cast<int>(JointType::kSlide)) {
        throw InputError(std::string("joint '") + m.jnt_names[j] + "' on the path to " + end_desc + " is a " +
                         joint_type_name(type) + " joint; armkin supports hinge and slide joints");
      }
      ChainJoint jnt;
      jnt.name = m.jnt_names[j];
      jnt.type = static_cast<JointType>(type);
      jnt.axis = vec3_at(m.jnt_axis, j);
      jnt.pos = vec3_at(m.jnt_pos, j);
      jnt.qpos0 = m.qpos0[m.jnt_qposadr[j]];
      jnt.limited = m.jnt_limited[j] != 0;
      jnt.lower = m.jnt_range[2 * j];
      jnt.upper = m.jnt_range[2 * j + 1];
      jnt.mj_id = j;
      jnt.qposadr = m.jnt_qposadr[j];
      jnt.dofadr = m.jnt_dofadr[j];
      chain.joints.push_back(jnt);
    }
    body.joint_end = static_cast<int>(chain.joints.size());
    chain.bodies.push_back(body);
  }

  std::vector<std::string> path_joints;
  for (const auto& j : chain.joints) path_joints.push_back(j.name);
  if (chain.joints.empty()) throw InputError("no joint on the path from the world to " + end_desc);

  if (spec.joints.empty()) {
    for (int j = 0; j < static_cast<int>(chain.joints.size()); ++j) chain.coord_joint.push_back(j);
  } else {
    for (const auto& name : spec.joints) {
      const int j = find_name(path_joints, name);
      if (j < 0) {
        const bool elsewhere = find_name(m.jnt_names, name) >= 0;
        throw InputError("joint '" + name + "' is " + (elsewhere ? "not on the path to " : "unknown; joints on the path to ") +
                         (elsewhere ? end_desc + "; joints on the path: " : end_desc + ": ") + join_names(path_joints));
      }
      if (chain.joints[j].coord >= 0) throw InputError("joint '" + name + "' is named twice in --joints");
      chain.joints[j].coord = static_cast<int>(chain.coord_joint.size());
      chain.coord_joint.push_back(j);
    }
    return chain;
  }
  for (int c = 0; c < chain.dof(); ++c) chain.joints[chain.coord_joint[c]].coord = c;
  return chain;
}

Chain swap_offsets(const Chain& chain, int i, int j) {
  const int n = chain.num_offsets();
  if (i < 0 || j < 0 || i >= n || j >= n || i == j) {
    std::vector<std::string> names;
    for (int k = 0; k < n; ++k) names.push_back(std::to_string(k) + " " + chain.offset(k).name);
    throw InputError("--swap needs two different offsets from 0 to " + std::to_string(n - 1) + " (" + join_names(names) +
                     "), got " + std::to_string(i) + "," + std::to_string(j));
  }
  Chain out = chain;
  const Offset a = chain.offset(i), b = chain.offset(j);
  out.set_offset(i, {a.name, b.pos, b.quat});
  out.set_offset(j, {b.name, a.pos, a.quat});
  return out;
}

void chain_to_qpos(const Chain& chain, const KinematicArrays& model, const double* q, double* qpos) {
  std::copy(model.qpos0.begin(), model.qpos0.end(), qpos);
  for (int c = 0; c < chain.dof(); ++c) qpos[chain.joints[chain.coord_joint[c]].qposadr] = q[c];
}

}  // namespace armkin
