// settle's spec: its fields (bound to SettleConfig) and its result's JSON.
#include <nlohmann/json.hpp>

#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/settle.hpp"
#include "fields.hpp"

namespace armkin::experiments {

const Spec<SettleConfig, SettleResult>& settle_spec() {
  using C = SettleConfig;
  static const Spec<C, SettleResult> spec([] {
    auto fields = settle_common_fields<C>();
    fields.push_back(
        Field(&C::kp, "kp", "position gain of the chain's servos, N m/rad (default: the model's)").unit("N m/rad"));
    add_settle_tail(fields, "add the gravity torque as a feed-forward on every step");
    fields.push_back(Field(&C::per_pose, "per_pose", "predicted against measured for every free-space pose (JSON: all poses)"));
    fields.push_back(Field(&C::compensate, "compensate",
                           "command the servo targets that make each solution the equilibrium under armkin's gravity "
                           "torques (only ctrl changes)"));
    return Spec<C, SettleResult>::Decl{
        .command = "settle",
        .summary = "command IK solutions to MuJoCo's servos and measure the gap",
        .fields = std::move(fields),
        .run = run_settle,
        .json = [](const SettleResult& r, const C& c) { return to_json(r, c.per_pose); },
        .physics = true,
    };
  }());
  return spec;
}

}  // namespace armkin::experiments
