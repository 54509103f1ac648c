// The run header every experiment's result carries: which model, which chain, how many poses or
// targets, which seed. Filled by one function, written to JSON by one function (apps/armkin).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "armkin/chain.hpp"

namespace armkin::experiments {

struct RunInfo {
  // What the run's items are: random poses (fk-diff, jacobian-diff...) or IK targets (ik,
  // settle...) or joint-space samples (workspace). The JSON key of the count is "poses",
  // "targets" or "samples" accordingly.
  enum class Items { kPoses, kTargets, kSamples };
  std::string model;                // the model file, as loaded
  std::string end_frame;            // the chain's end frame (a site or body name)
  std::vector<std::string> joints;  // the chain's coordinates, in order
  Items items = Items::kPoses;
  int64_t count = 0;                // how many poses, targets or samples the run drew
  uint64_t seed = 0;                // the seed they were drawn from
};

RunInfo run_info(const std::string& model_path, const Chain& chain, RunInfo::Items items, int64_t count,
                 uint64_t seed);

}  // namespace armkin::experiments
