// `armkin render`: a picture of the model at a pose, by MuJoCo's own renderer, offscreen.
#pragma once

#include <string>

#include "armkin/mujoco/render.hpp"
#include "cli.hpp"

namespace armkin::cli {

// The render itself, for commands that draw (render, lesson, model-diff --render): throws
// InputError(renderer_missing()) first when the build has no renderer.
mj::Image render_picture(const mj::Arm& arm, const mj::RenderConfig& config);

void add_render_command(Registry& reg);

}  // namespace armkin::cli
