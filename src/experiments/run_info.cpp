#include "armkin/experiments/run_info.hpp"

#include "armkin/error.hpp"

namespace armkin::experiments {

RunInfo run_info(const std::string& model_path, const Chain& chain, RunInfo::Items items, int count,
                 uint64_t seed) {
  return {model_path, chain.end().name, chain.coord_names(), items, count, seed};
}

void check_count(RunInfo::Items items, int count) {
  if (count < 1)
    throw InputError(std::string(items == RunInfo::Items::kPoses ? "--poses" : "--targets") +
                     " must be at least 1, got " + std::to_string(count));
}

}  // namespace armkin::experiments
