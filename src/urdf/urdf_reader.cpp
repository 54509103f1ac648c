// urdfdom into KinematicArrays (armkin/urdf.hpp). No MuJoCo here: this is the independent reading.
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <system_error>

#include "armkin/error.hpp"
#include "armkin/urdf.hpp"

namespace armkin::urdf {

namespace {

// Keeps urdfdom's messages (it logs through console_bridge) instead of printing them: library
// code prints nothing, and the first error becomes the InputError's text.
class CollectMessages : public console_bridge::OutputHandler {
 public:
  CollectMessages() : previous_(console_bridge::getOutputHandler()) { console_bridge::useOutputHandler(this); }
  ~CollectMessages() override { console_bridge::useOutputHandler(previous_); }
  CollectMessages(const CollectMessages&) = delete;
  CollectMessages& operator=(const CollectMessages&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error_.empty()) first_error_ = text;
  }
  const std::string& first_error() const { return first_error_; }

 private:
  console_bridge::OutputHandler* previous_;
  std::string first_error_;
};

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

KinematicArrays read_urdf(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError("URDF file '" + path + "' not found");
  ::urdf::ModelInterfaceSharedPtr model;
  {
    CollectMessages messages;
    model = ::urdf::parseURDFFile(path);
    if (!model || !model->getRoot())
      throw InputError("urdfdom cannot read '" + path + "': " +
                       (messages.first_error().empty() ? "no robot in it" : one_line(messages.first_error())));
  }

  KinematicArrays k;
  auto add_body = [&](const std::string& name, int parent, const ::urdf::Pose& X_PB) {
    k.body_names.push_back(name);
    k.body_parentid.push_back(parent);
    k.body_jntadr.push_back(-1);
    k.body_jntnum.push_back(0);
    k.body_pos.insert(k.body_pos.end(), {X_PB.position.x, X_PB.position.y, X_PB.position.z});
    // urdfdom holds (x, y, z, w), normalised from the rpy; armkin and MuJoCo are (w, x, y, z).
    const auto& r = X_PB.rotation;
    k.body_quat.insert(k.body_quat.end(), {r.w, r.x, r.y, r.z});
    return static_cast<int>(k.body_names.size()) - 1;
  };
  add_body("world", 0, ::urdf::Pose{});

  std::function<void(const ::urdf::LinkConstSharedPtr&, int, const ::urdf::JointConstSharedPtr&)> visit =
      [&](const ::urdf::LinkConstSharedPtr& link, int parent, const ::urdf::JointConstSharedPtr& joint) {
        const int body = add_body(link->name, parent, joint ? joint->parent_to_joint_origin_transform : ::urdf::Pose{});
        if (joint && joint->mimic)  // as the MuJoCo path refuses it (model_file.cpp)
          throw InputError("joint '" + joint->name + "' in '" + path +
                           "' has <mimic>, which armkin does not model (its chain coordinates are independent); "
                           "remove the <mimic> or make the joint fixed");
        if (joint && joint->type != ::urdf::Joint::FIXED) {
          int type = 0;
          bool limited = false;
          switch (joint->type) {
            case ::urdf::Joint::REVOLUTE: type = static_cast<int>(JointType::kHinge); limited = true; break;
            case ::urdf::Joint::CONTINUOUS: type = static_cast<int>(JointType::kHinge); break;
            case ::urdf::Joint::PRISMATIC: type = static_cast<int>(JointType::kSlide); limited = true; break;
            default:
              throw InputError("joint '" + joint->name + "' in '" + path +
                               "' is floating or planar; armkin's URDF reader takes revolute, continuous, "
                               "prismatic and fixed joints");
          }
          const auto& a = joint->axis;
          const double n = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
          if (!(n > 0) || !std::isfinite(n))
            throw InputError("joint '" + joint->name + "' in '" + path + "' has a zero or non-finite axis");
          k.body_jntadr[body] = k.njnt;
          k.body_jntnum[body] = 1;
          k.jnt_names.push_back(joint->name);
          k.jnt_type.push_back(type);
          k.jnt_bodyid.push_back(body);
          k.jnt_qposadr.push_back(k.nq);
          k.jnt_dofadr.push_back(k.nv);
          k.jnt_limited.push_back(limited ? 1 : 0);
          k.jnt_axis.insert(k.jnt_axis.end(), {a.x / n, a.y / n, a.z / n});
          k.jnt_pos.insert(k.jnt_pos.end(), {0.0, 0.0, 0.0});
          const bool has_limits = limited && joint->limits;
          k.jnt_range.insert(k.jnt_range.end(), {has_limits ? joint->limits->lower : 0.0, has_limits ? joint->limits->upper : 0.0});
          k.qpos0.push_back(0);
          ++k.njnt;
          ++k.nq;
          ++k.nv;
        }
        for (const auto& child : link->child_links) visit(child, body, child->parent_joint);
      };
  visit(model->getRoot(), 0, nullptr);
  k.nbody = static_cast<int>(k.body_names.size());
  return k;
}

}  // namespace armkin::urdf
