#include "armkin/experiments/run_info.hpp"

#include "armkin/error.hpp"

namespace armkin::experiments {

RunInfo run_info(const std::string& model_path, const Chain& chain, RunInfo::Items items, int64_t count,
                 uint64_t seed) {
  return {model_path, chain.end().name, chain.coord_names(), items, count, seed};
}

}  // namespace armkin::experiments
