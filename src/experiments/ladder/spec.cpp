// ladder's spec: the settle family's common fields (bound to LadderConfig) and its result's JSON.
#include <nlohmann/json.hpp>

#include "../settle/fields.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/settle.hpp"

namespace armkin::experiments {

const Spec<LadderConfig, LadderResult>& ladder_spec() {
  using C = LadderConfig;
  static const Spec<C, LadderResult> spec({
      .command = "ladder",
      .summary = "the error ladder: geometry, finite differences, servo, contact",
      .fields = settle_common_fields<C>(),
      .run = run_ladder,
      .physics = true,
  });
  return spec;
}

}  // namespace armkin::experiments
