// The cache of large batch outputs: fk's (N, 3) and (N, 3, 3) and jacobian's (N, 6, n) arrays
// of 1 MiB or more are blocks that go back to a small cache when their NumPy array is freed, so
// that the next batch writes into pages already touched (output_cache.cpp says why and how much).
#pragma once

#include <vector>

#include "common.hpp"

namespace armkin::py_bind {

// A new float64 array of `shape`: NumPy's own allocation below 1 MiB, else a cached block that no
// live array uses.
py::array_t<double> output_array(std::vector<py::ssize_t> shape);
// Each Arm made and destroyed: while none is alive, no block is kept.
void output_cache_arm_made();
void output_cache_arm_gone();
// armkin._output_cache(): {'blocks', 'bytes'} held now, and the bounds.
py::dict output_cache_stats();

}  // namespace armkin::py_bind
