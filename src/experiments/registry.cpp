// The registry: every experiment, in the CLI's order. Adding one is one line here.
#include <nlohmann/json.hpp>

#include <stdexcept>

#include "armkin/experiments/bench.hpp"
#include "armkin/experiments/calibrate.hpp"
#include "armkin/experiments/dynamics_diff.hpp"
#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/lesson/report.hpp"
#include "armkin/experiments/model_diff.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/experiments/render.hpp"
#include "armkin/experiments/settle.hpp"
#include "armkin/experiments/workspace.hpp"

namespace armkin::experiments {

const std::vector<Experiment>& registry() {
  // One line per experiment: its declaration and its run (beside its Config struct).
  static const std::vector<Experiment> all{
      fk_diff_spec().entry(),
      break_spec().entry(),
      dynamics_diff_spec().entry(),
      jacobian_diff_spec().entry(),
      eps_sweep_spec().entry(),
      rank_spec().entry(),
      ik_spec().entry(),
      workspace_spec().entry(),
      model_diff_spec().entry(),
      calibrate_spec().entry(),
      settle_spec().entry(),
      kp_sweep_spec().entry(),
      ladder_spec().entry(),
      bench_spec().entry(),
      render_spec().entry(),
      lesson_spec().entry(),
  };
  return all;
}

const Experiment* find_experiment(const std::string& command) {
  for (const auto& e : registry())
    if (e.params().command == command) return &e;
  return nullptr;
}

nlohmann::json run_experiment(const std::string& command, const Args& args) {
  const Experiment* e = find_experiment(command);
  if (!e) throw std::logic_error("no declared experiment '" + command + "'");
  return e->run(args);
}

nlohmann::json params_json() {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& e : registry()) {
    const ExperimentParams& d = e.params();
    nlohmann::json ps = nlohmann::json::array();
    for (const auto& p : d.params)
      ps.push_back({{"name", p.name},
                    {"kind", to_string(p.kind)},
                    {"default", p.optional ? nlohmann::json(nullptr) : nlohmann::json(p.default_text)},
                    {"unit", p.unit},
                    {"min", p.min},
                    {"max", p.max},
                    {"choices", p.choices},
                    {"help", render_marked(marks_of(p.help))},  // other parameters by name (declared text: {name})
                    {"positional", p.positional},
                    {"optional", p.optional},
                    {"required", p.required()}});
    out.push_back({{"command", d.command},
                   {"python_name", d.python_name()},
                   {"help", d.help},
                   {"chain", d.chain},
                   {"model", d.chain || d.model_only},
                   {"params", ps}});
  }
  return out;
}

}  // namespace armkin::experiments
