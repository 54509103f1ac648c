// The kinematic chain: the fixed offsets and joints on the path from the world to one end frame.
//
// A chain is extracted once from a compiled model and never changes afterwards. It is built from
// KinematicArrays, a MuJoCo-free copy of the mjModel fields the chain needs, so that a model
// compiled by any MuJoCo (the native 2.2 library, or MuJoCo 3 through the Node oracle) gives a
// chain the same way.
#pragma once

#include <string>
#include <vector>

#include "armkin/spatial.hpp"

namespace armkin {

// Joint types, numbered as MuJoCo's mjtJoint.
enum class JointType : int { kFree = 0, kBall = 1, kSlide = 2, kHinge = 3 };

// The mjModel fields a chain is made from. Shapes and sentinels follow mjModel.
struct KinematicArrays {
  int nq = 0, nv = 0, nbody = 0, njnt = 0, nsite = 0;
  std::vector<std::string> body_names;  // (nbody)
  std::vector<std::string> jnt_names;   // (njnt)
  std::vector<std::string> site_names;  // (nsite)
  std::vector<int> body_parentid;       // (nbody); world is body 0, its own parent
  std::vector<int> body_jntadr;         // (nbody); -1: no joints
  std::vector<int> body_jntnum;         // (nbody)
  std::vector<double> body_pos;         // (nbody x 3), m, in the parent frame
  std::vector<double> body_quat;        // (nbody x 4), (w, x, y, z), in the parent frame
  std::vector<int> jnt_type;            // (njnt), mjtJoint
  std::vector<int> jnt_bodyid;          // (njnt)
  std::vector<int> jnt_qposadr;         // (njnt)
  std::vector<int> jnt_dofadr;          // (njnt)
  std::vector<int> jnt_limited;         // (njnt), 0 or 1
  std::vector<double> jnt_axis;         // (njnt x 3), unit, in the body frame
  std::vector<double> jnt_pos;          // (njnt x 3), m, anchor in the body frame
  std::vector<double> jnt_range;        // (njnt x 2), rad or m
  std::vector<double> qpos0;            // (nq), the reference configuration
  std::vector<int> site_bodyid;         // (nsite)
  std::vector<double> site_pos;         // (nsite x 3), m, in the body frame
  std::vector<double> site_quat;        // (nsite x 4), in the body frame
};

// Which end frame, and which joints are the chain's coordinates.
struct ChainSpec {
  std::string site = "gripperframe";  // used when body is empty
  std::string body;                   // a body end frame; overrides site when not empty
  std::vector<std::string> joints;    // empty: every joint on the path; else a subset, in order
};

struct ChainJoint {
  std::string name;
  JointType type = JointType::kHinge;
  Vec3 axis{};            // jnt_axis, unit, in the body frame
  Vec3 pos{};             // jnt_pos, m, the anchor in the body frame
  double qpos0 = 0;       // the angle (rad) or displacement (m) at which the body sits at its offset
  bool limited = false;
  double lower = 0, upper = 0;  // jnt_range when limited
  int mj_id = -1;               // joint id in the model
  int qposadr = -1;             // address in the model's qpos
  int dofadr = -1;              // address in the model's qvel / Jacobian columns
  int coord = -1;               // index in the chain's q; -1: held at qpos0
};

struct ChainBody {
  std::string name;
  int mj_id = -1;
  Vec3 pos{};            // body_pos: offset in the parent frame, m
  Quat quat{1, 0, 0, 0};  // body_quat: orientation in the parent frame
  int joint_begin = 0;   // this body's joints are joints[joint_begin, joint_end)
  int joint_end = 0;
};

enum class EndKind { kSite, kBody };

struct EndFrame {
  EndKind kind = EndKind::kSite;
  std::string name;
  int mj_id = -1;         // site id or body id in the model
  Vec3 pos{};             // site_pos in the last body's frame (zero for a body end frame)
  Quat quat{1, 0, 0, 0};  // site_quat (null for a body end frame)
};

// A fixed offset of the chain, the T_k of T_WE = T_base (prod_k T_k J_k(q_k)) T_tip: the offset of
// each body from the first one that carries a joint, then the end frame's offset. The fixed
// bodies before the first joint form the base mount and are not numbered.
struct Offset {
  std::string name;
  Vec3 pos{};
  Quat quat{1, 0, 0, 0};
};

struct Chain {
  std::vector<ChainBody> bodies;   // from the world's child to the end frame's body
  std::vector<ChainJoint> joints;  // every joint on the path, in model order
  std::vector<int> coord_joint;    // (dof): joint index of each chain coordinate
  EndFrame end;

  int dof() const { return static_cast<int>(coord_joint.size()); }
  std::vector<std::string> coord_names() const;
  // Index in bodies of the first body that carries a joint.
  int first_moving_body() const;
  // Offsets in chain order, the end frame last.
  int num_offsets() const { return static_cast<int>(bodies.size()) - first_moving_body() + 1; }
  Offset offset(int i) const;
  void set_offset(int i, const Offset& o);
};

// Builds the chain from the world to spec's end frame. Throws InputError for an unknown site,
// body or joint (naming the valid ones), a ball or free joint on the path, or a path with no
// joint in it.
Chain extract_chain(const KinematicArrays& model, const ChainSpec& spec);

// A copy of the chain with offsets i and j exchanged (the "break" experiment).
// Throws InputError when an index is out of range.
Chain swap_offsets(const Chain& chain, int i, int j);

// The model's full qpos for the chain coordinates q: qpos0 everywhere, q at the chain's joints.
void chain_to_qpos(const Chain& chain, const KinematicArrays& model, const double* q,
                   double* qpos);

}  // namespace armkin
