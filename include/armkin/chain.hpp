// The kinematic chain: the fixed offsets and joints on the path from the world to one end frame.
//
// A chain is extracted once from a compiled model and never changes afterwards. It is built from
// KinematicArrays, a MuJoCo-free copy of the mjModel fields the chain needs, so that a model
// compiled by any MuJoCo (the native 2.2 library, or MuJoCo 3 through the Node oracle) gives a
// chain the same way.
#pragma once

#include <array>
#include <cstdint>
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
  // Geoms, for the arm's extent (armkin workspace --usable). Empty when the source has none.
  int ngeom = 0;
  std::vector<std::string> geom_names;  // (ngeom)
  std::vector<int> geom_type;           // (ngeom), mjtGeom
  std::vector<int> geom_bodyid;         // (ngeom)
  std::vector<int> geom_contype;        // (ngeom)
  std::vector<int> geom_conaffinity;    // (ngeom)
  std::vector<double> geom_size;        // (ngeom x 3), m
  std::vector<double> geom_pos;         // (ngeom x 3), m, in the body frame
  std::vector<double> geom_quat;        // (ngeom x 4), in the body frame
  std::vector<double> geom_rbound;      // (ngeom), radius of the bounding sphere, m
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

// A fixed rigid transform of the joint-frame form below: R and p in full, and the shape of R, so
// that the kernel multiplies by it with as few operations as it needs.
struct FixedTransform {
  enum class Kind : int {
    kGeneral,      // a full rotation matrix
    kAboutX,       // R = Rx(alpha), stored as cos_x and sin_x (exactly 0 and +-1 for quarter turns)
    kPermutation,  // a signed permutation (every turn a multiple of 90 degrees), not about x
    kIdentity,     // R is exactly the identity: only the translation
  };
  Mat3 R{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major
  Vec3 p{};                           // m
  Kind kind = Kind::kGeneral;
  double cos_x = 1, sin_x = 0;           // kAboutX
  std::array<int, 3> column{0, 1, 2};    // kPermutation: column j of the product R_WP R is
  std::array<double, 3> sign{1, 1, 1};   // sign[j] times column column[j] of R_WP
};

// The chain in joint-frame form: the input of the fast FK kernel, derived from the offsets above
// by build_joint_frames. The end frame is
//   T_WE = F_0 M_0(q) F_1 M_1(q) ... F_{n-1} M_{n-1}(q) F_tip,
// where joint k's frame J_k has its origin at the joint's anchor and its z axis along the joint's
// axis, M_k turns about (hinge) or moves along (slide) that z axis, and F_k is the fixed transform
// from the previous joint's frame (the world for k = 0) to J_k: a product of body offsets, computed
// once. Each frame's twist about its own z axis is free; it is chosen so that F_k is a rotation
// about x alone wherever the previous joint is a hinge that can absorb the rest as a constant
// angle. Entries within 1e-15 of 0 or +-1 in a rotation that is a multiple of 90 degrees are
// snapped to those values, which is what lets most arms' fixed rotations cost nothing.
struct JointFrame {
  FixedTransform F;   // from the previous joint frame (P) to this one (J)
  double offset = 0;  // M_k's angle (rad) or displacement (m) is q[coord] + offset: -qpos0, plus
                      // the part of the next frame's rotation that this hinge absorbed...
  int quarter_turns = 0;  // ...plus quarter_turns * pi/2 (0 to 3): the absorbed multiples of 90
                          // degrees, applied exactly by swapping and negating sin and cos
  int coord = -1;     // chain coordinate; -1: held at qpos0, where M_k is the identity
  int joint = -1;     // index in Chain::joints
  bool slide = false;
  // What the kernel does at this frame (from F.kind, slide and coord), so that it branches once.
  enum class Step : int {
    kTurn,         // a moving hinge after a translation-only F
    kTurnAboutX,   // a moving hinge after F = Rx(alpha): one combined rotation
    kTurnQuarterX,  // a moving hinge after F = Rx(+-90 or 180 degrees): a swap, then the turn
    kTurnGeneral,  // a moving hinge after a general F
    kSlide,        // a moving slide after any F
    kHeld,         // a held joint: F alone
  };
  Step step = Step::kHeld;
};

// Geom types, numbered as MuJoCo's mjtGeom (those armkin bounds exactly; the rest use rbound).
enum class GeomType : int { kPlane = 0, kHfield = 1, kSphere = 2, kCapsule = 3, kEllipsoid = 4, kCylinder = 5,
                            kBox = 6, kMesh = 7 };

// A geom of the arm, placed in a joint frame of the fast kernel's form, so that its world pose is
// the running frame after joint `frame` times (R_JG, p_JG). Geoms of bodies off the path (a
// gripper's jaw) hang on their nearest chain body, with the joints in between held at qpos0.
struct ChainGeom {
  std::string name;
  int mj_id = -1;
  int frame = -1;  // index in Chain::frames; -1: fixed in the world (the base, before any joint)
  Mat3 R_JG{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec3 p_JG{};
  GeomType type = GeomType::kSphere;
  Vec3 size{};            // geom_size, m
  double rbound = 0;      // geom_rbound, m
  int contype = 1, conaffinity = 1;
};

struct Chain {
  std::vector<ChainBody> bodies;   // from the world's child to the end frame's body
  std::vector<ChainJoint> joints;  // every joint on the path, in model order
  std::vector<int> coord_joint;    // (dof): joint index of each chain coordinate
  EndFrame end;
  std::vector<JointFrame> frames;  // (joints) the joint-frame form, in joint order
  std::vector<uint64_t> quarter_turns;  // (joints rounded up to 8) frames[k].quarter_turns, then
                                        // zeros: read by the kernel as whole vectors
  std::vector<double> offsets;          // (joints rounded up to 8) frames[k].offset, then zeros
  bool coords_in_order = false;         // frames[k].coord == k for every k: q is read as vectors
  FixedTransform tip;              // F_tip: the end frame in the last joint's frame
  std::vector<ChainGeom> geoms;    // every geom of the arm (the bodies under the first chain body)

  int dof() const { return static_cast<int>(coord_joint.size()); }
  std::vector<std::string> coord_names() const;
  // Index in bodies of the first body that carries a joint.
  int first_moving_body() const;
  // Offsets in chain order, the end frame last.
  int num_offsets() const { return static_cast<int>(bodies.size()) - first_moving_body() + 1; }
  Offset offset(int i) const;
  void set_offset(int i, const Offset& o);  // also rebuilds the joint-frame form
};

// Derives chain.frames and chain.tip from the bodies, joints and end frame. extract_chain and
// set_offset call it; call it again after editing those fields by hand.
void build_joint_frames(Chain& chain);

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
