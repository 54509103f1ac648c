// A second, independent reading of URDF: urdfdom (the ROS parser) straight into the arrays a
// chain is built from, without MuJoCo. fk-diff --reader urdfdom checks it against MuJoCo's own
// import of the same file. Part of the model-I/O layer (model_io.hpp): it takes the layer's
// ModelFile, whose format says it is URDF, and keeps urdfdom's own parser for the file's text
// (the independent reading). This header includes neither MuJoCo nor urdfdom.
#pragma once

#include <string>

#include "armkin/chain.hpp"
#include "armkin/model_io.hpp"

namespace armkin::urdf {

// Reads path with urdfdom and lays it out as MuJoCo compiles a URDF with fusestatic="false"
// (armkin's loader sets it, so that fixed links keep their frames):
//   - body 0 is the world; the root link is body 1, at the world's origin, with no joint;
//   - every other link is a body whose frame is its parent joint's origin (xyz, and rpy as
//     fixed-axis roll, then pitch, then yaw: R = Rz(yaw) Ry(pitch) Rx(roll)) in the parent link;
//   - the joint sits at that body's origin (jnt_pos 0) with its axis in that frame, normalised
//     (urdfdom's default (1, 0, 0) when absent); revolute: a limited hinge, continuous: an
//     unlimited hinge, prismatic: a limited slide, fixed: no joint; qpos0 is 0;
//   - bodies depth first from the root, parents before children (sibling order is urdfdom's,
//     which may differ from MuJoCo's: compare by name); no sites.
// Throws InputError for a file whose format is not URDF ("urdfdom reads URDF files; '<path>' is
// MJCF"), with urdfdom's message when it cannot parse the file, and for floating or planar
// joints (not supported).
KinematicArrays read_urdf(const ModelFile& file);
// urdfdom on path directly (no format check): also throws "URDF file '<path>' not found".
KinematicArrays read_urdf(const std::string& path);

}  // namespace armkin::urdf
