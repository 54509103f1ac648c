// Where the experiments get MuJoCo's answers: the linked MuJoCo 2.2, or MuJoCo 3.3.8 through the
// Node oracle (armkin/mujoco/oracle3.hpp). Both give the model's arrays, the chain built from them, and
// one mj::ReferencePose per pose, so an experiment is written once for either.
#pragma once

#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/oracle3.hpp"

namespace armkin::experiments {

enum class Oracle {
  kMujoco2,  // the MuJoCo library armkin is linked with (Debian: 2.2.2)
  kMujoco3,  // MuJoCo 3.3.8 (mujoco-js) in Node
};

// The --oracle help text of the commands that take one.
inline constexpr const char* kOracleHelp =
    "reference: mujoco2 (the linked MuJoCo) or mujoco3 (MuJoCo 3.3.8 in Node, oracle/mujoco3)";

// "mujoco2" or "mujoco3". Throws InputError for any other name, listing the valid ones.
Oracle parse_oracle(const std::string& name);
std::string oracle_name(Oracle oracle);

// The linked MuJoCo: the compiled model and one mjData for its answers.
struct LinkedMujoco {
  mj::ModelPtr model;
  mj::DataPtr data;
};

// A model compiled by the chosen MuJoCo, and the chain extracted from what that MuJoCo compiled.
struct ReferenceArm {
  std::string model_path;
  std::string mujoco_version;  // e.g. "2.2.2" or "3.3.8"
  KinematicArrays arrays;
  Chain chain;
  std::variant<LinkedMujoco, oracle3::Model> engine;  // which MuJoCo answers, with its state
  std::vector<std::string> notes;  // the linked MuJoCo: what loading dropped from the file (model_file.hpp)

  Oracle oracle() const { return std::holds_alternative<LinkedMujoco>(engine) ? Oracle::kMujoco2 : Oracle::kMujoco3; }
  // "mujoco 3.3.8": the label the JSON output carries under "oracle".
  std::string label() const { return "mujoco " + mujoco_version; }
};

// Loads model_path (empty: the embedded SO-101) in the chosen MuJoCo (one Node call for
// kMujoco3) and extracts the chain for spec.
ReferenceArm load_reference_arm(const std::string& model_path, const ChainSpec& spec, Oracle oracle);

// Calls visit(k, reference) for each pose k of qs (poses x chain.dof() coordinates), in order.
// kMujoco2 answers pose by pose, reusing one ReferencePose; kMujoco3 asks Node once for all of
// them, so sample every pose before calling this. With jacobians, jacp and jacr are filled
// (kMujoco3 always fills them).
using ReferenceVisitor = std::function<void(int pose, const mj::ReferencePose& reference)>;
void visit_references(ReferenceArm& arm, const std::vector<double>& qs, bool jacobians,
                      const ReferenceVisitor& visit);

}  // namespace armkin::experiments
