// kp-sweep's spec: its fields (bound to KpSweepConfig) and its result's JSON. Its run is settle's
// session at each gain (settle/run.cpp: the two share the physics loop).
#include <nlohmann/json.hpp>

#include "../settle/fields.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/settle.hpp"

namespace armkin::experiments {

const Spec<KpSweepConfig, KpSweepResult>& kp_sweep_spec() {
  using C = KpSweepConfig;
  static const Spec<C, KpSweepResult> spec([] {
    auto fields = settle_common_fields<C>();
    fields.push_back(Field(&C::kp_list, "kp_list", "comma-separated gains, N m/rad (default: " +
                                                       default_text(KpSweepConfig{}.kp_list) + ")")
                         .unit("N m/rad")
                         .optional());
    add_settle_tail(fields, "add the gravity feed-forward in every run");
    return Spec<C, KpSweepResult>::Decl{
        .command = "kp-sweep",
        .summary = "the settle experiment at several servo gains",
        .fields = std::move(fields),
        .run = run_kp_sweep,
        .physics = true,
    };
  }());
  return spec;
}

}  // namespace armkin::experiments
