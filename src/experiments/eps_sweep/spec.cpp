// eps-sweep's spec: its fields (bound to EpsSweepConfig) and its result's JSON.
#include <nlohmann/json.hpp>

#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/lesson/figures.hpp"

namespace armkin::experiments {

namespace {
nlohmann::json valley_json(const experiments::Valley& v) { return {{"eps", v.eps}, {"worst", v.worst}}; }
}  // namespace

nlohmann::json to_json(const experiments::EpsSweepResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows)
    rows.push_back({{"eps", row.eps}, {"forward", row.forward}, {"central", row.central}, {"complex_step", row.complex_step}});
  nlohmann::json lesson = nlohmann::json::array();
  for (const auto& f : experiments::lesson_forward_column()) lesson.push_back({{"eps", f.at}, {"forward", f.value}});
  nlohmann::json j = to_json(r.run);
  j.update({{"command", "eps-sweep"},
            {"rows", rows},
            {"valley", {{"forward", valley_json(r.forward)}, {"central", valley_json(r.central)}}},
            {"machine_eps", r.machine_eps},
            {"sqrt_machine_eps", r.sqrt_machine_eps},
            {"cbrt_machine_eps", r.cbrt_machine_eps},
            {"lesson_forward", lesson}});
  return j;
}

namespace {
std::vector<FieldDecl<EpsSweepConfig>> eps_sweep_fields() {
  using C = EpsSweepConfig;
  std::vector<FieldDecl<C>> f{
      Field(&C::eps, "eps", "comma-separated steps (default: 1e-2,1e-4,...,1e-12)").unit("m or rad").optional(),
      Field(&C::fine, "fine", "1e-1 to 1e-14, four steps a decade")};
  for (auto& d : poses_and_seed<C>(kMaxSweepPoses)) f.push_back(std::move(d));
  return f;
}
}  // namespace

const Spec<EpsSweepConfig, EpsSweepResult>& eps_sweep_spec() {
  static const Spec<EpsSweepConfig, EpsSweepResult> spec(
      {"eps-sweep", "finite-difference step sweep against mj_jacSite", eps_sweep_fields(), run_eps_sweep});
  return spec;
}

}  // namespace armkin::experiments
