// Every installed armkin header in one include. The core (armkin::core) needs no MuJoCo to
// compile or link; the bridge's functions (armkin/mujoco/, armkin::mujoco) and the urdfdom
// reader (armkin/urdf.hpp, armkin::urdf) need their libraries only where they are called.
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

#include "armkin/mujoco/calls.hpp"
#include "armkin/mujoco/collision.hpp"
#include "armkin/mujoco/messages.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/mujoco/physics.hpp"
#include "armkin/mujoco/png.hpp"
#include "armkin/mujoco/render.hpp"
#include "armkin/mujoco/version.hpp"
