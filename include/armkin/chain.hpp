// The kinematic chain: the fixed offsets and joints on the path from the world to one end frame.
//
// A chain is extracted once from a compiled model and never changes afterwards. It is built from
// KinematicArrays, a MuJoCo-free copy of the mjModel fields the chain needs, so that a model
// compiled by any MuJoCo version, or read from the file's text (armkin/mjcf_text.hpp) or by
// urdfdom (armkin/urdf.hpp), gives a chain the same way.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "armkin/spatial.hpp"

namespace armkin {

// Joint types, numbered as MuJoCo's mjtJoint.
enum class JointType : int { kFree = 0, kBall = 1, kSlide = 2, kHinge = 3 };

// The mjModel fields a chain is made from, listed once (as MuJoCo's mjxmacro.h lists its own):
// X(type, name, count, per_row) for a field of count x per_row entries, count being one of the
// sizes nbody, njnt, nsite, nq, ngeom. KinematicArrays, the copy from a compiled mjModel
// (src/mujoco/model.cpp) and the size check (check_sizes) all expand this one list. Shapes and
// sentinels follow mjModel:
//   body_parentid  world is body 0, its own parent      body_jntadr  -1: no joints
//   body_pos       m, in the parent frame               body_quat    (w, x, y, z), in the parent frame
//   jnt_type       mjtJoint                             jnt_limited  0 or 1
//   jnt_axis       unit, in the body frame              jnt_pos      m, the anchor in the body frame
//   jnt_range      rad or m                             qpos0        the reference configuration
//   site_pos       m, in the body frame                 site_quat    in the body frame
//   geom_type      mjtGeom                              geom_size    m, MuJoCo's per-type sizes
//   geom_pos       m, in the body frame                 geom_quat    in the body frame
//   geom_rbound    m, the bounding sphere's radius      (geoms: for workspace --usable; a source
//                                                        without geoms leaves ngeom 0)
#define ARMKIN_KINEMATIC_FIELDS(X) \
  X(int, body_parentid, nbody, 1)  \
  X(int, body_jntadr, nbody, 1)    \
  X(int, body_jntnum, nbody, 1)    \
  X(double, body_pos, nbody, 3)    \
  X(double, body_quat, nbody, 4)   \
  X(int, jnt_type, njnt, 1)        \
  X(int, jnt_bodyid, njnt, 1)      \
  X(int, jnt_qposadr, njnt, 1)     \
  X(int, jnt_dofadr, njnt, 1)      \
  X(int, jnt_limited, njnt, 1)     \
  X(double, jnt_axis, njnt, 3)     \
  X(double, jnt_pos, njnt, 3)      \
  X(double, jnt_range, njnt, 2)    \
  X(double, qpos0, nq, 1)          \
  X(int, site_bodyid, nsite, 1)    \
  X(double, site_pos, nsite, 3)    \
  X(double, site_quat, nsite, 4)   \
  X(int, geom_type, ngeom, 1)      \
  X(int, geom_bodyid, ngeom, 1)    \
  X(int, geom_contype, ngeom, 1)   \
  X(int, geom_conaffinity, ngeom, 1) \
  X(double, geom_size, ngeom, 3)   \
  X(double, geom_pos, ngeom, 3)    \
  X(double, geom_quat, ngeom, 4)   \
  X(double, geom_rbound, ngeom, 1)
// The mass properties inverse dynamics reads (armkin/dynamics.hpp), listed once like the fields
// above: the MuJoCo sources (src/mujoco/model.cpp, armkin.from_mujoco) copy them; a source
// without masses (the text reader, urdfdom) leaves all of them empty, and its chain has none.
//   body_mass     kg                                   body_inertia  kg m^2, principal, in the inertial frame
//   body_ipos     m, the inertial frame in the body    body_iquat    its orientation in the body frame
//   dof_armature  kg m^2 (kg for a slide)
// body_ipos and body_iquat are the inertial frame as mj_kinematics places it (resolve_sameframe
// writes them), so that the centre of mass is MuJoCo's xipos to rounding.
#define ARMKIN_INERTIAL_FIELDS(X)   \
  X(double, body_mass, nbody, 1)    \
  X(double, body_inertia, nbody, 3) \
  X(double, body_ipos, nbody, 3)    \
  X(double, body_iquat, nbody, 4)   \
  X(double, dof_armature, nv, 1)
// The names, one per object: X(name, count, mjModel's name address field).
#define ARMKIN_KINEMATIC_NAMES(X)         \
  X(body_names, nbody, name_bodyadr)      \
  X(jnt_names, njnt, name_jntadr)         \
  X(site_names, nsite, name_siteadr)      \
  X(geom_names, ngeom, name_geomadr)

struct KinematicArrays {
  int nq = 0, nv = 0, nbody = 0, njnt = 0, nsite = 0, ngeom = 0;
  // The compiling MuJoCo's quaternion arithmetic, which the MuJoCo-order kernel mirrors.
  MujocoArithmetic mujoco_arithmetic = MujocoArithmetic::kV2;
#define ARMKIN_NAMES_MEMBER(name, count, adr) std::vector<std::string> name;  // (count)
  ARMKIN_KINEMATIC_NAMES(ARMKIN_NAMES_MEMBER)
#undef ARMKIN_NAMES_MEMBER
#define ARMKIN_FIELD_MEMBER(type, name, count, per_row) std::vector<type> name;  // (count x per_row)
  ARMKIN_KINEMATIC_FIELDS(ARMKIN_FIELD_MEMBER)
  ARMKIN_INERTIAL_FIELDS(ARMKIN_FIELD_MEMBER)
#undef ARMKIN_FIELD_MEMBER
  // m->opt.gravity, m/s^2, in the world frame; zero where the model disables gravity.
  Vec3 gravity{0, 0, -9.81};
  // Whether the mass properties above were read (all of them, or none).
  bool has_inertia() const { return !body_mass.empty(); }
};

// Throws InputError naming the first field whose size does not match its count (source says
// where the arrays came from, e.g. "model arrays"). extract_chain calls it, so a short array
// is never read past its end, whoever filled it.
void check_sizes(const KinematicArrays& arrays, const std::string& source);

// MuJoCo's compiler marks a site or geom whose offset is its body's frame or inertial frame
// (mjtSameFrame: 2.2 only when exactly equal, 3.x and later within about 1e-6), and mj_kinematics
// then copies that frame instead of applying the offset (mj_local2Global). resolve_sameframe
// writes into site_pos/site_quat and geom_pos/geom_quat the offsets mj_kinematics applies: the
// body frame is (0, identity) and the inertial frame is (body_ipos, body_iquat), itself resolved
// by body_sameframe. Applying those is bit-identical to the copy. Every MuJoCo source calls it.
struct SameFrameArrays {
  std::vector<int> body_sameframe, site_sameframe, geom_sameframe;  // mjtSameFrame, 0 to 4
  std::vector<double> body_ipos, body_iquat;                        // (nbody x 3), (nbody x 4)
};
// Throws InputError (naming source) for a size that does not match or a code outside 0 to 4.
// With mass properties, body_ipos and body_iquat become the inertial frames mj_kinematics applies.
void resolve_sameframe(KinematicArrays& arrays, const SameFrameArrays& same, const std::string& source);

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

// A link offset: a fixed transform of the chain, the T_k of T_WE = T_base (prod_k T_k J_k(q_k))
// T_tip: the offset of each body from the first one that carries a joint, then the end frame's.
// The fixed bodies before the first joint form the base mount and are not numbered. (Not to be
// confused with a joint's motion offset, JointFrame::motion_offset, which is an angle.)
struct LinkOffset {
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
// when the chain is made. The end frame is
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
  double motion_offset = 0;  // M_k's angle (rad) or displacement (m) is q[coord] + motion_offset:
                             // -qpos0, plus the part of the next frame's rotation that this
                             // hinge absorbed...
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
  int frame = -1;  // index in Chain::frames(); -1: fixed in the world (the base, before any joint)
  Mat3 R_JG{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec3 p_JG{};
  GeomType type = GeomType::kSphere;
  Vec3 size{};        // geom_size, m
  double rbound = 0;  // geom_rbound, m
  int contype = 1, conaffinity = 1;
};

// The rigid load a joint frame carries (inverse dynamics, armkin/dynamics.hpp): every body that
// moves with joint frame k until the next joint, with the bodies hanging off the path (held at
// qpos0) and past the end frame lumped on, in the frame after joint k's motion (J_k). Composite
// mass, centre of mass and rotational inertia about that centre (parallel-axis theorem), computed
// once at extraction (docs/conventions.md).
struct LinkInertia {
  double mass = 0;                      // kg
  Vec3 com{};                           // m, in J_k
  Mat3 inertia{0, 0, 0, 0, 0, 0, 0, 0, 0};  // kg m^2, about com, axes of J_k, row-major
  // What the gravity-only pass reads, derived from the above and the frames: the mass of this
  // load and every later one, and this load's first moment plus the later loads' mass at the next
  // frame's fixed origin (F_{k+1}.p; a slide's motion is added when it is known), in J_k.
  double subtree_mass = 0;  // kg
  Vec3 first_moment{};      // kg m
};

// Immutable once made: extract_chain builds one from a model's arrays, with_link_offsets and
// swap_link_offsets build a changed copy, and nothing edits a chain in place, so the joint-frame form derived from the
// bodies and joints can never fall out of step with them. A default-constructed chain is empty
// (no joints); it exists so that a chain can be a member that is assigned later.
class Chain {
 public:
  Chain() = default;

  // The path as extracted.
  const std::vector<ChainBody>& bodies() const { return bodies_; }    // world's child to the end body
  const std::vector<ChainJoint>& joints() const { return joints_; }   // every joint on the path, model order
  const std::vector<int>& coord_joint() const { return coord_joint_; }  // (dof) joint index of each coordinate
  const EndFrame& end() const { return end_; }

  int dof() const { return static_cast<int>(coord_joint_.size()); }
  std::vector<std::string> coord_names() const;
  // Index in bodies() of the first body that carries a joint.
  int first_moving_body() const;
  // Link offsets in chain order, the end frame's last.
  int num_link_offsets() const { return static_cast<int>(bodies_.size()) - first_moving_body() + 1; }
  LinkOffset link_offset(int i) const;

  // The joint-frame form that the fast FK kernel runs, derived from the above at construction.
  const std::vector<JointFrame>& frames() const { return frames_; }  // (joints) in joint order
  const FixedTransform& tip() const { return tip_; }  // F_tip: the end frame in the last joint's frame
  // (joints rounded up to 8) frames()[k].quarter_turns and .motion_offset, then zeros: read by the
  // kernel as whole vectors.
  const std::vector<uint64_t>& quarter_turns() const { return quarter_turns_; }
  const std::vector<double>& motion_offsets() const { return motion_offsets_; }
  bool coords_in_order() const { return coords_in_order_; }  // frames()[k].coord == k for every k
  // fingerprint() below, computed once when the chain is made (the chain never changes after).
  uint64_t fingerprint() const { return fingerprint_; }
  // The number of bodies and of joints in one word (bodies in the high half): what an FK workspace
  // is sized by, compared in one instruction on every FK call.
  uint64_t shape() const { return shape_; }
  // Every geom of the arm (the bodies under the first chain body), placed at extraction in the
  // joint frames above, sorted by frame. with_link_offsets keeps each in its joint frame.
  const std::vector<ChainGeom>& geoms() const { return geoms_; }
  // The MuJoCo-order kernel's quaternion arithmetic: the extracting MuJoCo's.
  MujocoArithmetic mujoco_arithmetic() const { return mujoco_arithmetic_; }
  // Mass properties, when the source had them (KinematicArrays::has_inertia): one LinkInertia per
  // joint frame (frames()), the model's gravity (m/s^2, world) and each coordinate's
  // dof_armature (dof). with_link_offsets keeps each load in its joint frame.
  bool has_inertia() const { return has_inertia_; }
  const std::vector<LinkInertia>& inertias() const { return inertias_; }
  const Vec3& gravity() const { return gravity_; }
  const std::vector<double>& armature() const { return armature_; }
  // The loads again, in columns for the inverse dynamics' vector pass over the frames: field f
  // (kLoadMass, kLoadCom + i, kLoadInertia + 3 i + j) of frame k at load_columns()[f * stride + k],
  // stride = the frames rounded up to 8 (quarter_turns().size()); the padding zero.
  enum LoadColumn : int { kLoadMass = 0, kLoadCom = 1, kLoadInertia = 4, kLoadColumns = 13 };
  const std::vector<double>& load_columns() const { return load_columns_; }

 private:
  friend Chain extract_chain(const KinematicArrays& model, const ChainSpec& spec);
  friend Chain with_link_offsets(const Chain& chain, const std::vector<LinkOffset>& offsets);
  friend Chain with_geoms(const Chain& chain, std::vector<ChainGeom> geoms);
  void set_link_offset(int i, const LinkOffset& o);  // for with_link_offsets, on its own copy
  void build_joint_frames();
  void place_geoms(const KinematicArrays& m);
  void place_inertias(const KinematicArrays& m);
  void sum_loads();  // LinkInertia::subtree_mass and first_moment, load_columns_: after the frames and loads
  struct Placement;
  Placement placement(const KinematicArrays& m) const;

  std::vector<ChainBody> bodies_;
  std::vector<ChainJoint> joints_;
  std::vector<int> coord_joint_;
  EndFrame end_;
  std::vector<JointFrame> frames_;
  std::vector<uint64_t> quarter_turns_;
  std::vector<double> motion_offsets_;
  bool coords_in_order_ = false;
  FixedTransform tip_;
  uint64_t fingerprint_ = 0;
  uint64_t shape_ = 0;
  std::vector<ChainGeom> geoms_;
  MujocoArithmetic mujoco_arithmetic_ = MujocoArithmetic::kV2;
  bool has_inertia_ = false;
  std::vector<LinkInertia> inertias_;
  std::vector<double> load_columns_;  // inertias_ in columns (sum_loads)
  Vec3 gravity_{};
  std::vector<double> armature_;
};

// Builds the chain from the world to spec's end frame. Throws InputError for an unknown site,
// body or joint (naming the valid ones), a ball or free joint on the path, or a path with no
// joint in it; with mass properties, for a negative or non-finite mass, inertia or armature, or
// principal inertias that break the triangle inequality (A + B >= C), of a body the chain moves.
Chain extract_chain(const KinematicArrays& model, const ChainSpec& spec);

// A hash of every number and index the chain's kinematics depend on (offsets, joints, limits, end
// frame, coordinates): two chains with the same fingerprint compute the same FK. Workspaces that
// hold chain-specific data (IkWorkspace's limits and seed table) record it, so that one made for
// another chain is refused.
inline uint64_t fingerprint(const Chain& chain) { return chain.fingerprint(); }


// A new chain with every link offset's pos and quat replaced by offsets' (num_link_offsets() of
// them, in link_offset order; names are kept): a fitted or calibrated model. chain is unchanged.
// Throws InputError when the count differs.
Chain with_link_offsets(const Chain& chain, const std::vector<LinkOffset>& offsets);

// A new chain with link offsets i and j exchanged (the "break" experiment); chain is unchanged.
// Throws InputError when an index is out of range or i == j.
Chain swap_link_offsets(const Chain& chain, int i, int j);
// A copy of chain with only the given geoms (a subset of chain.geoms(), e.g. those that can touch
// the floor), sorted by frame as extraction sorts them.
Chain with_geoms(const Chain& chain, std::vector<ChainGeom> geoms);

// The one rule for which geoms are the arm's (ngeom entries, 1: the arm), used by the chain's own
// geoms (Chain::geoms, the workspace's floor bound), MuJoCo's floor check, the settle runs and the
// renderer: a geom on the chain's first body or on a body under it (the chain starts at a
// top-level body, so this is the arm's whole tree: its base, the path, the bodies hanging off it),
// except planes (a floor or a wall, unbounded; MuJoCo collides no plane with a plane). Bodies are
// numbered as MuJoCo numbers them, parents before children; a geom whose body is out of range is
// not the arm's.
std::vector<unsigned char> arm_geom_mask(const Chain& chain, int nbody, const int* body_parentid, int ngeom,
                                         const int* geom_bodyid, const int* geom_type);

// The model's full qpos (nq) for the chain coordinates q: qpos0 everywhere, q at the chain's
// joints. The one qpos fill: the MuJoCo bridge and the floor check both use it.
void chain_to_qpos(const Chain& chain, const double* qpos0, int nq, const double* q, double* qpos);
inline void chain_to_qpos(const Chain& chain, const KinematicArrays& model, const double* q, double* qpos) {
  chain_to_qpos(chain, model.qpos0.data(), model.nq, q, qpos);
}

}  // namespace armkin
