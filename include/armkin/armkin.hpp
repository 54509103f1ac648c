// The core's headers in one include: armkin::core, which needs no MuJoCo to compile or link, and
// the urdfdom reader (armkin/urdf.hpp, armkin::urdf), which needs its library only where it is
// called. The MuJoCo bridge's headers have their own umbrella, armkin/mujoco.hpp.
// The experiments' headers (armkin/experiments/) are the CLI's and the Python module's, not
// installed (docs/conventions.md, "Installed headers").
#pragma once

#include "armkin/version.hpp"

#include "armkin/batch.hpp"
#include "armkin/chain.hpp"
#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/ik.hpp"
#include "armkin/jacobian.hpp"
#include "armkin/kinematic_fit.hpp"
#include "armkin/mjcf_text.hpp"
#include "armkin/mjcf_write.hpp"
#include "armkin/model_io.hpp"
#include "armkin/random.hpp"
#include "armkin/spatial.hpp"
#include "armkin/stats.hpp"
#include "armkin/text.hpp"
#include "armkin/urdf.hpp"

