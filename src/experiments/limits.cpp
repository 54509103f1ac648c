#include "armkin/experiments/limits.hpp"

#include "armkin/experiments/params.hpp"

namespace armkin::experiments {

void check_count(const std::string& flag, long long value, long long max) {
  if (value < 1 || value > max)
    throw ParamError(flag + " must be from 1 to " + std::to_string(max) + ", got " + std::to_string(value));
}

}  // namespace armkin::experiments
