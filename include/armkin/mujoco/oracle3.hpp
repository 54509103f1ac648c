// The second oracle: MuJoCo 3.3.8 (the official WebAssembly build, npm mujoco-js) run in Node.
//
// armkin links MuJoCo 2.2, which cannot load the upstream SO-101. This bridge starts
// `node oracle/mujoco3/oracle.mjs` (no shell), writes one JSON request on its stdin and reads one
// JSON reply from its stdout (protocol: oracle/mujoco3/README.md). It returns the same shapes as
// the native bridge: KinematicArrays for extract_chain, and mj::ReferencePose per pose.
//
// Every call starts a fresh Node process that compiles the model again (about 3 s for the
// upstream SO-101, spent on its meshes), so ask for all poses or settle runs in one call.
//
// Errors are InputError with one line: Node missing or broken, mujoco-js not installed, or the
// oracle's own message (a model MuJoCo 3 rejects, an unknown site, ...).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/physics.hpp"
#include "armkin/spatial.hpp"

namespace armkin::oracle3 {

// The Node executable: $ARMKIN_NODE when set (a path), else `node` on PATH.
// Throws InputError when it is not there.
std::string node_executable();

// oracle.mjs: under share/armkin/oracle/mujoco3 next to the installed binary, else in the source
// tree armkin was built from. Throws InputError when neither has it with mujoco-js installed.
std::string oracle_script();

// The actuator fields of the compiled model a settle run needs.
struct ActuatorArrays {
  int nu = 0;
  std::vector<std::string> names;  // (nu); "" for unnamed
  std::vector<int> trntype;        // (nu), mjtTrn; 0: a joint
  std::vector<int> trnid;          // (nu x 2); [0] the joint id for trntype 0
  std::vector<double> gainprm;     // (nu x 3), the first three of mjNGAIN, as compiled
  std::vector<double> biasprm;     // (nu x 3), the first three of mjNBIAS, as compiled
};

// A model as MuJoCo 3 compiled it.
struct Model {
  std::string path;            // the MJCF file
  std::string mujoco_version;  // mj_versionString(), e.g. "3.3.8"
  KinematicArrays arrays;
  ActuatorArrays actuators;
  int ngeom = 0;
  double timestep = 0;                // opt.timestep, s
  std::vector<std::string> warnings;  // "<phase>: <text>" as the oracle reported them
};

// Compiles model_path in MuJoCo 3 and returns its arrays (one Node call).
Model load(const std::string& model_path);

// MuJoCo 3's answers for chain poses: qs holds the chain coordinates of each pose, pose after
// pose (poses x chain.dof()), and every other joint sits at qpos0, as in mj::reference. The chain
// must come from model (extract_chain(model.arrays, ...)). One Node call for all poses; jacp and
// jacr are always filled (mj_jacSite, or mj_jacBody for a body end frame, chain columns only).
// When reloaded is given, it receives the model as compiled by this call.
std::vector<mj::ReferencePose> references(const Model& model, const Chain& chain,
                                          const std::vector<double>& qs,
                                          Model* reloaded = nullptr);

// ---- settle runs --------------------------------------------------------------------------

struct SettleRun {
  std::vector<double> ctrl;  // (nu) position targets, rad or m
  std::vector<double> qpos;  // (nq) start state; empty: qpos0 (mj_resetData)
  int steps = 0;             // mj_step calls
};

// Stiffer position servos: gainprm[0] = kp and biasprm[1] = -kp for these actuators (biasprm[2],
// the damping, is kept). Applies to every run.
struct GainOverride {
  std::vector<int> actuator_ids;
  double kp = 0;  // N m/rad
};

struct SettleRequest {
  std::vector<SettleRun> runs;
  std::optional<GainOverride> gain_override;
  // Before every step: qfrc_applied = the gravity part of qfrc_bias at the current qpos, i.e.
  // ideal gravity compensation, not limited by actuator force ranges.
  bool gravity_comp = false;
  std::string floor_geom;  // geom name for the contact flag; empty: no flag
};

// One run's end: mj::SettleOutcome (physics.hpp), the same struct as the linked MuJoCo's; the
// oracle fills p_WE, speed, the contact fields, qpos, qvel, ncon and time.
using SettleOutcome = mj::SettleOutcome;

struct SettleReply {
  Model model;                        // as compiled for these runs (actuators before the override)
  std::vector<SettleOutcome> runs;    // in request order
};

// Runs the settle runs in MuJoCo 3 (one Node call). end names the end frame (its site, or its
// body when body is set; joints are ignored). Throws InputError for a ctrl or qpos of the wrong
// length, an unknown end frame or floor geom, or a bad actuator id.
SettleReply settle(const std::string& model_path, const ChainSpec& end, const SettleRequest& request);

}  // namespace armkin::oracle3
