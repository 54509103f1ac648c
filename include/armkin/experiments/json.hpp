// Every experiment result as one JSON object: what `armkin <command> --json` prints and what
// armkin.experiments returns (src/experiments/json.cpp). One to_json per result struct; the run
// header comes first in each.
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

nlohmann::json to_json(const SettleResult& r, bool per_pose = false);
nlohmann::json to_json(const KpSweepResult& r);
nlohmann::json to_json(const LadderResult& r);
nlohmann::json to_json(const BenchResult& r);
// timing: the wall-clock seconds (not deterministic).
nlohmann::json to_json(const WorkspaceResult& r, bool timing = false);
nlohmann::json to_json(const ModelDiffResult& r);
// written: the model file calibrate wrote ("" for none: null).
nlohmann::json to_json(const CalibrateResult& r, const std::string& written = "");

}  // namespace armkin::experiments
