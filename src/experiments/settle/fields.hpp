// The fields every settle-family experiment takes (settle, kp-sweep, ladder), in the CLI's order,
// and the two that follow each one's own: one declaration for the three specs.
#pragma once

#include <string>
#include <vector>

#include "armkin/experiments/framework/field.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/experiments/settle.hpp"

namespace armkin::experiments {

template <class Config>
std::vector<FieldDecl<Config>> settle_common_fields() {
  // seconds and the gains keep their own checks in the run (a C++ caller's config is checked too).
  return {targets_field<Config>(kMaxSettleTargets, "number of IK targets (FK of random angles within the limits)"),
          seed_field<Config>(),
          Field(&Config::seconds, "seconds", "simulated time per pose, s, at most 3600").unit("s"),
          Field(&Config::start, "start",
                "where each run starts: home (the model's qpos0) or solution (at rest at the IK solution)")
              .named_choice(kSettleStartNames, "start", "starts"),
          ik_method_field<Config>("the IK solver whose solutions are commanded: default or dls (the lesson's)")};
}

// The gravity feed-forward (its help the experiment's) and the settled speed: after each one's own.
template <class Config>
void add_settle_tail(std::vector<FieldDecl<Config>>& fields, std::string gravity_help) {
  fields.push_back(Field(&Config::gravity_comp, "gravity_comp", std::move(gravity_help)));
  fields.push_back(Field(&Config::unsettled_speed, "unsettled_speed",
                         "end-frame speed above which a pose has not settled, m/s")
                       .unit("m/s"));
}

}  // namespace armkin::experiments
