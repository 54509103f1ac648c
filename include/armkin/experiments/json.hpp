// Every experiment result as one JSON object: what `armkin <command> --json` prints and what
// armkin.experiments returns. Each result's to_json is declared in its experiment's header and
// defined in its folder; this header gathers them for the faces, with the run header that comes
// first in each (src/experiments/json.cpp).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "armkin/experiments/bench.hpp"
#include "armkin/experiments/calibrate.hpp"
#include "armkin/experiments/dynamics_diff.hpp"
#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/model_diff.hpp"
#include "armkin/experiments/run_info.hpp"
#include "armkin/experiments/settle.hpp"
#include "armkin/experiments/workspace.hpp"

namespace armkin::experiments {

// model, end_frame, joints, the count under "poses", "targets" or "samples", seed.
nlohmann::json to_json(const RunInfo& run);

}  // namespace armkin::experiments
