// The run header every result's JSON starts with (each result's to_json is in its experiment's
// folder, beside its spec).
#include "armkin/experiments/json.hpp"

namespace armkin::experiments {

nlohmann::json to_json(const experiments::RunInfo& run) {
  return {{"model", run.model},
          {"end_frame", run.end_frame},
          {"joints", run.joints},
          {run.items == experiments::RunInfo::Items::kPoses     ? "poses"
           : run.items == experiments::RunInfo::Items::kTargets ? "targets"
                                                                 : "samples",
           run.count},
          {"seed", run.seed}};
}

}  // namespace armkin::experiments
