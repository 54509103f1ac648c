// The MuJoCo bridge's headers in one include (target armkin::mujoco): loading a model file,
// MuJoCo's reference answers, collision, physics, rendering and their messages. The headers name
// no MuJoCo type: a consumer compiles them without MuJoCo's headers and links libmujoco through
// armkin::mujoco. The core is armkin/armkin.hpp.
#pragma once

#include "armkin/mujoco/calls.hpp"
#include "armkin/mujoco/collision.hpp"
#include "armkin/mujoco/messages.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/mujoco/physics.hpp"
#include "armkin/mujoco/png.hpp"
#include "armkin/mujoco/render.hpp"
#include "armkin/mujoco/version.hpp"
