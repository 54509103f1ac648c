// An MJCF file of a chain with fitted kinematic parameters: what `armkin calibrate --write-model`
// writes. No MuJoCo: tinyxml2 prints the document; the numbers are the fitted chain's own, to 17 digits.
//
// The file holds the chain alone: its bodies in a nest from the world (the first with the fitted
// base folded into its offset), each with its offset and joints (hinge or slide, axis, anchor,
// range; a fitted zero offset becomes the joint's ref), a small placeholder inertial so that
// MuJoCo accepts moving bodies without geometry, and the end site with the fitted tool transform.
// Geoms, actuators and bodies off the path are not written: the file is for kinematics.
#pragma once

#include <string>

#include "armkin/chain.hpp"
#include "armkin/kinematic_fit.hpp"

namespace armkin {

// The end site is named as the chain's end frame when that is a site; for a body end frame the
// tool transform becomes a site named kCalibratedToolSite on that body.
inline constexpr const char* kCalibratedToolSite = "calibrated_tool";

// Throws InputError for a joint sign other than +-1 (a fit with searched signs is written with the
// axis reversed, so -1 is fine).
std::string write_calibrated_mjcf(const Chain& chain, const KinematicParams& values, const std::string& model_name);

}  // namespace armkin
