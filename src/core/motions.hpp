// The fast FK kernel's joint motions, shared with the inverse dynamics (src/core/dynamics.cpp) so
// that both turn each joint by the same sine and cosine, computed once, not a second way.
#pragma once

#include "armkin/chain.hpp"

namespace armkin::detail {

// For every joint frame k of chain.frames(): x[k] = q[coord] + motion_offset (0 for a held joint),
// and s[k], c[k] the sine and cosine of x[k] + quarter_turns * pi/2 (trig.hpp's sin_cos_lanes, libm's
// values outside its range). Each array holds at least chain.quarter_turns().size() values (the
// frames rounded up to 8): whole vectors are written.
void joint_motions(const Chain& chain, const double* q, double* x, double* s, double* c);

}  // namespace armkin::detail
