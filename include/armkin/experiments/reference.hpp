// Where fk-diff and jacobian-diff get MuJoCo's answers: the linked MuJoCo. It gives the model's
// arrays, the chain built from them, and one mj::ReferencePose per pose.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/model_io.hpp"
#include "armkin/mujoco/model.hpp"

namespace armkin::experiments {

// A model compiled by the linked MuJoCo, the chain extracted from what it compiled, and one
// mjData for its answers.
struct ReferenceArm {
  std::string model_path;
  std::string mujoco_version;  // mj_versionString(), e.g. "2.2.2"
  KinematicArrays arrays;
  Chain chain;
  mj::ModelPtr model;
  mj::DataPtr data;
  std::vector<std::string> notes;  // what loading dropped from the file (model_file.hpp)
  // The file as read once (model_io.hpp), its document pre-edited for MuJoCo: fk-diff's text
  // reader and urdfdom's format check read it instead of parsing the file again.
  std::optional<ModelFile> file;
};

// Loads model_path (empty: the embedded SO-101) and extracts the chain for spec.
ReferenceArm load_reference_arm(const std::string& model_path, const ChainSpec& spec);

// Calls visit(k, reference) for each pose k of qs (poses x chain.dof() coordinates), in order,
// reusing one ReferencePose. With jacobians, jacp and jacr are filled.
using ReferenceVisitor = std::function<void(int pose, const mj::ReferencePose& reference)>;
void visit_references(ReferenceArm& arm, const std::vector<double>& qs, bool jacobians,
                      const ReferenceVisitor& visit);

}  // namespace armkin::experiments
