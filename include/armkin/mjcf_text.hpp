// The kinematic numbers of an MJCF file as its text writes them, read without MuJoCo: the
// lesson's "hard-code the numbers from the XML" check. `fk-diff --offsets-from text` builds the
// chain from these arrays, so that the compiled model enters only as the reference.
#pragma once

#include <string>

#include "armkin/chain.hpp"
#include "armkin/model_io.hpp"

namespace armkin {

// Reads an MJCF file's document (model_io.hpp: the files it <include>s are spliced in place as
// MuJoCo does, relative to the main file's directory) and returns the arrays a chain is made
// from, numbered as MuJoCo numbers them: bodies in depth-first document order, each body's
// joints and sites in the order they appear, joints and sites of the world first. A command that
// also compiles the file passes the ModelFile the MuJoCo loader read, so the file is parsed once.
//
// The frame numbers are taken as written: body pos and quat, joint axis and pos, site pos and
// quat, with MuJoCo's defaults where an attribute is absent (pos 0, quat 1 0 0 0, axis 0 0 1).
// Quaternions and joint axes are normalised as MuJoCo's compiler does (each entry divided by the
// Euclidean norm), since files give them with 6 to 8 digits. Joint type, range and limited
// follow default classes (childclass, class); a hinge's ref and range are converted from degrees
// under compiler angle="degree" (MuJoCo's default).
//
// Throws InputError with one line naming the element and attribute for anything that sets a
// frame any other way: euler, axisangle, xyaxes, zaxis, fromto on a body or site; a default
// class that sets a frame attribute (joint pos, axis or ref; site pos, quat or their
// alternatives); compiler angle="degree" together with an axis-angle; compiler
// coordinate="global" or fusestatic="true"; <frame>, <replicate>, <composite>, <flexcomp>,
// <attach>. Also for a URDF ("<path> has no <mujoco> root element") and a number that does not
// parse.
KinematicArrays read_mjcf_text(const ModelFile& file);
// read_model_file(model_path), then the above: also throws read_model_file's errors (a file that
// is missing or not XML, a number that is not finite, a bad <include>).
KinematicArrays read_mjcf_text(const std::string& model_path);

// Checks that arrays read from the text number the model as the compiled arrays do: the same
// bodies (names, parents), joints (names, bodies, types, qpos and dof addresses) and sites
// (names, bodies), so that a chain built from the text addresses the compiled model correctly.
// Throws InputError naming the first difference. Compares no frame number.
void check_same_structure(const KinematicArrays& text, const KinematicArrays& compiled);

}  // namespace armkin
