#include "armkin/experiments/reference.hpp"

#include <utility>

#include "armkin/error.hpp"
#include "armkin/mujoco/model_file.hpp"

namespace armkin::experiments {

Oracle parse_oracle(const std::string& name) {
  if (name == "mujoco2") return Oracle::kMujoco2;
  if (name == "mujoco3") return Oracle::kMujoco3;
  throw InputError("unknown oracle '" + name + "'; oracles: mujoco2, mujoco3");
}

std::string oracle_name(Oracle oracle) { return oracle == Oracle::kMujoco3 ? "mujoco3" : "mujoco2"; }

ReferenceArm load_reference_arm(const std::string& model_path, const ChainSpec& spec, Oracle oracle) {
  ReferenceArm arm;
  arm.model_path = model_path.empty() ? mj::default_model_path() : model_path;
  if (oracle == Oracle::kMujoco2) {
    mj::LoadedModel loaded = mj::load_model_file(arm.model_path);
    arm.notes = std::move(loaded.notes);
    LinkedMujoco linked{std::move(loaded.model), nullptr};
    linked.data = mj::make_data(linked.model.get());
    arm.arrays = mj::kinematic_arrays(linked.model.get());
    arm.mujoco_version = mj::version();
    arm.engine = std::move(linked);
  } else {
    oracle3::Model compiled = oracle3::load(arm.model_path);
    arm.arrays = compiled.arrays;
    arm.mujoco_version = compiled.mujoco_version;
    arm.engine = std::move(compiled);
  }
  // The chain comes from the arrays this MuJoCo compiled: MuJoCo 2.2 may not load the file at all.
  arm.chain = extract_chain(arm.arrays, spec);
  return arm;
}

void visit_references(ReferenceArm& arm, const std::vector<double>& qs, bool jacobians,
                      const ReferenceVisitor& visit) {
  const int n = arm.chain.dof();
  const int poses = n > 0 ? static_cast<int>(qs.size() / n) : 0;
  if (poses == 0) return;
  if (auto* linked = std::get_if<LinkedMujoco>(&arm.engine)) {
    mj::ReferencePose ref;
    for (int k = 0; k < poses; ++k) {
      mj::reference(linked->model.get(), linked->data.get(), arm.chain, qs.data() + static_cast<size_t>(k) * n,
                    jacobians, ref);
      visit(k, ref);
    }
    return;
  }
  const std::vector<mj::ReferencePose> refs =
      oracle3::references(std::get<oracle3::Model>(arm.engine), arm.chain, qs);
  for (int k = 0; k < poses; ++k) visit(k, refs[k]);
}

}  // namespace armkin::experiments
