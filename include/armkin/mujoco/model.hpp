// armkin's bridge to a compiled MuJoCo model: loading, chain extraction and MuJoCo's reference
// answers. This header does not include <mujoco/mujoco.h>; the MuJoCo types are only declared.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/mujoco/version.hpp"  // version(): the linked MuJoCo
#include "armkin/spatial.hpp"

struct mjModel_;
struct mjData_;

namespace armkin::mj {

struct ModelDeleter {
  void operator()(mjModel_* m) const;
};
struct DataDeleter {
  void operator()(mjData_* d) const;
};
using ModelPtr = std::unique_ptr<mjModel_, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData_, DataDeleter>;

// The embedded SO-101 scene (models/so101/scene.xml), looked up next to the installed
// executable first, then in the source tree it was built from. Throws InputError if neither
// exists.
std::string default_model_path();

// Compiles an MJCF file. Throws InputError with MuJoCo's message when the file is missing or
// MuJoCo rejects it.
ModelPtr load_model(const std::string& path);
DataPtr make_data(const mjModel_* m);

// Copies out of a compiled model the arrays a chain is built from.
KinematicArrays kinematic_arrays(const mjModel_* m);

// Reference results from MuJoCo for one chain: data.qpos is qpos0 except at the chain's joints.
struct ReferencePose {
  Vec3 p_WE{};                  // site_xpos (or xpos for a body end frame)
  Mat3 R_WE{};                  // site_xmat (or xmat)
  std::vector<Vec3> p_WB;       // (chain bodies) data.xpos
  std::vector<Mat3> R_WB;       // (chain bodies) data.xmat
  std::vector<Vec3> axis_W;     // (chain joints) data.xaxis
  std::vector<Vec3> anchor_W;   // (chain joints) data.xanchor
  std::vector<double> jacp;     // (3 x dof) mj_jacSite / mj_jacBody, chain columns only
  std::vector<double> jacr;     // (3 x dof)
};

// MuJoCo's world-frame arrays after mj_kinematics, in mjData's layout: xpos (nbody x 3), xmat
// (nbody x 9), xanchor and xaxis (njnt x 3), the end frame's position and matrix, and
// (optionally) its jacp and jacr (3 x nv).
struct WorldArrays {
  const double* xpos = nullptr;
  const double* xmat = nullptr;
  const double* xanchor = nullptr;
  const double* xaxis = nullptr;
  const double* p_WE = nullptr;
  const double* R_WE = nullptr;
  const double* jacp = nullptr;  // null: no Jacobian
  const double* jacr = nullptr;
  int nv = 0;
};

// Picks the chain's bodies, joints, end frame and Jacobian columns out of w: the one gather of
// MuJoCo's answers (reference() below calls it).
void gather_reference(const Chain& chain, const WorldArrays& w, ReferencePose& out);

// Runs mj_kinematics for the chain coordinates q and fills the pose fields. With jacobians, it
// also runs mj_comPos (mj_jacSite needs cdof and subtree_com) and fills jacp and jacr.
void reference(const mjModel_* m, mjData_* d, const Chain& chain, const double* q,
               bool jacobians, ReferencePose& out);

// MuJoCo's inverse dynamics at the chain's dofs (tau, dof): qpos from q (qpos0 elsewhere), qvel
// and qacc qd and qdd at the chain's dofs and zero elsewhere (null: zero), then mj_kinematics,
// mj_comPos, mj_comVel and mj_rne(m, d, qdd ? 1 : 0, .), the reference of armkin/dynamics.hpp.
void reference_rne(const mjModel_* m, mjData_* d, const Chain& chain, const double* q, const double* qd,
                   const double* qdd, double* tau);

// arm_geom_mask (chain.hpp) over the compiled model: the one rule for which geoms are the arm's.
// The floor check (collision.hpp), the settle runs (physics.hpp) and the renderer use it.
std::vector<unsigned char> arm_geoms(const mjModel_* m, const Chain& chain);

// Number of warnings MuJoCo has recorded in d since it was made or reset, and a one-line
// description of the first kind that fired ("" when none).
int warning_count(const mjData_* d, std::string* first = nullptr);

}  // namespace armkin::mj

namespace armkin::mj {

// A compiled model with its chain, extracted once; the common input of every experiment.
struct Arm {
  std::string model_path;
  ModelPtr model;
  KinematicArrays arrays;
  Chain chain;
  std::vector<std::string> notes;  // what loading dropped from the file, one line each (model_file.hpp)
};

// Loads model_path (empty: the embedded SO-101), MJCF or URDF, for kinematics (mesh files that are
// missing are dropped: armkin/mujoco/model_file.hpp) and extracts the chain for spec.
Arm load_arm(const std::string& model_path, const ChainSpec& spec);

}  // namespace armkin::mj
