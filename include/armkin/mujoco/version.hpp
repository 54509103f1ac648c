// What differs between the MuJoCo versions armkin builds against, decided in one place
// (src/mujoco/version.cpp). Versions are numbered as mj_version() numbers them: 222 is 2.2.2 and
// 338 is 3.3.8; from 4.0 on the number is major * 1000000 + minor * 1000 + patch (4002000 is 4.2.0).
// This header does not include <mujoco/mujoco.h>.
#pragma once

#include <string>

#include "armkin/chain.hpp"

namespace armkin::mj {

// mj_version() of the linked library.
int linked_version();
// mjVERSION_HEADER of the headers armkin was compiled with.
int header_version();
// Throws std::runtime_error when the two differ: a header of one MuJoCo met the library of another.
// Every face calls it before it loads a model (the CLI's main, the Python module's import).
void check_linked_version();

// (major, minor, patch) of a version number in either scheme, compared as one number.
struct VersionParts {
  int major = 0, minor = 0, patch = 0;
  int ordinal() const { return major * 10000 + minor * 100 + patch; }
};
VersionParts version_parts(int version);
// "2.2.2" for 222, "4.2.0" for 4002000.
std::string version_text(int version);
// The linked library's, e.g. "4.2.0".
std::string version();
// At least major.minor.patch.
bool at_least(int version, int major, int minor, int patch);

// MuJoCo 3 added MJCF attributes that 2.x rejects; for kinematics armkin drops those that place
// no frame (model_file.hpp) when the compiling MuJoCo is older than 3.0.
bool rejects_mujoco3_attributes(int version);
// The upstream Menagerie SO-101 needs MuJoCo 3.1.3 or later (implicitfast, position kv, ...).
bool loads_upstream_so101(int version);
constexpr const char* kUpstreamSo101Needs = "3.1.3";

// MuJoCo's URDF reader applies a continuous joint's <limit> (a limited hinge) in 2.2.2, and
// leaves it unlimited, as URDF says, in 4.2.0 (the two checked; 3.x is taken as 2.x).
bool urdf_limits_continuous_joints(int version);

// The arithmetic of mj_kinematics' quaternion helpers in this version, which the MuJoCo-order
// kernel mirrors (recorded in the chain at extraction: KinematicArrays::mujoco_arithmetic).
MujocoArithmetic mujoco_arithmetic(int version);

}  // namespace armkin::mj
