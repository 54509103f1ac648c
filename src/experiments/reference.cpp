#include "armkin/experiments/reference.hpp"

#include <utility>

#include "armkin/mujoco/model_file.hpp"

namespace armkin::experiments {

ReferenceArm load_reference_arm(const std::string& model_path, const ChainSpec& spec) {
  ReferenceArm arm;
  arm.model_path = model_path.empty() ? mj::default_model_path() : model_path;
  arm.file = read_model_file(arm.model_path);
  mj::LoadedModel loaded = mj::load_model_file(*arm.file);
  arm.notes = std::move(loaded.notes);
  arm.model = std::move(loaded.model);
  arm.data = mj::make_data(arm.model.get());
  arm.arrays = mj::kinematic_arrays(arm.model.get());
  arm.mujoco_version = mj::version();
  arm.chain = extract_chain(arm.arrays, spec);
  return arm;
}

void visit_references(ReferenceArm& arm, const std::vector<double>& qs, bool jacobians,
                      const ReferenceVisitor& visit) {
  const int n = arm.chain.dof();
  const int poses = n > 0 ? static_cast<int>(qs.size() / n) : 0;
  mj::ReferencePose ref;
  for (int k = 0; k < poses; ++k) {
    mj::reference(arm.model.get(), arm.data.get(), arm.chain, qs.data() + static_cast<size_t>(k) * n, jacobians,
                  ref);
    visit(k, ref);
  }
}

}  // namespace armkin::experiments
