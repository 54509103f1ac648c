// The one place where armkin decides what differs between MuJoCo versions (see version.hpp).
#include "armkin/mujoco/version.hpp"

#include <mujoco/mujoco.h>

#include <stdexcept>

namespace armkin::mj {

int linked_version() { return mj_version(); }
int header_version() { return mjVERSION_HEADER; }

void check_linked_version() {
  if (header_version() != linked_version())
    throw std::runtime_error("armkin was compiled with the headers of MuJoCo " + version_text(header_version()) +
                             " but loaded the library of MuJoCo " + version_text(linked_version()) +
                             "; rebuild armkin against the MuJoCo it runs with");
}

VersionParts version_parts(int v) {
  // Up to 3.x mj_version() was 100 major + 10 minor + patch (222, 338); from 4.0 on it is
  // 1000000 major + 1000 minor + patch (4002000).
  if (v >= 1000000) return {v / 1000000, v / 1000 % 1000, v % 1000};
  return {v / 100, v / 10 % 10, v % 10};
}

std::string version_text(int v) {
  const VersionParts p = version_parts(v);
  return std::to_string(p.major) + "." + std::to_string(p.minor) + "." + std::to_string(p.patch);
}

std::string version() { return version_text(linked_version()); }

bool at_least(int v, int major, int minor, int patch) {
  return version_parts(v).ordinal() >= VersionParts{major, minor, patch}.ordinal();
}

bool rejects_mujoco3_attributes(int v) { return !at_least(v, 3, 0, 0); }

bool loads_upstream_so101(int v) { return at_least(v, 3, 1, 3); }

bool urdf_limits_continuous_joints(int v) { return !at_least(v, 4, 0, 0); }

MujocoArithmetic mujoco_arithmetic(int v) {
  // mju_normalize4 in 2.x always multiplies by 1/|q|; 3.x (checked on 3.3.8) leaves a quaternion
  // that is unit to 1e-15 alone; 4.x (checked on 4.2.0) also adds the products of mju_mulQuat,
  // mju_quat2Mat's diagonal and mju_normalize4 in pairs, e.g. (a0 b0 - a1 b1) + (-a2 b2 - a3 b3).
  if (!at_least(v, 3, 0, 0)) return MujocoArithmetic::kV2;
  if (!at_least(v, 4, 0, 0)) return MujocoArithmetic::kV3;
  return MujocoArithmetic::kV4;
}

}  // namespace armkin::mj
