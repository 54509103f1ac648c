// `armkin render`: a picture of the model at a pose, by MuJoCo's own renderer, offscreen.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "armkin/mujoco/model_file.hpp"
#include "armkin/mujoco/render.hpp"
#include "cli.hpp"

namespace armkin::cli {

// The render itself, for commands that draw (render, lesson, model-diff --render): throws
// InputError(renderer_missing()) first when the build has no renderer.
mj::Image render_picture(const mj::Arm& arm, const mj::RenderConfig& config);

// The camera as JSON: azimuth_deg, elevation_deg, distance_m, lookat_m.
nlohmann::json camera_json(const mj::Camera& camera);

// What a picture of a settled arm against its target draws (render --target, the lesson's
// pictures): the floor translucent and without its reflection, the target as a sphere in
// marker_rgba (a colour no arm geom has) and (with rod) a rod from it to the solid arm's tool in
// the same colour, labelled (with label) with its length in mm at its middle, or (with config's
// camera set) nearer its left end where the text would run off the picture's right edge.
void add_target(mj::RenderConfig& config, const mj::Arm& arm, const Vec3& target_W, bool rod = true,
                bool label = true);

// The named points of a picture, each [x, y] in pixels from the top-left corner (y down) as the
// picture's own camera projects it (mj::project), null when behind the camera: tool (the solid
// arm's end frame), ghost_tool (with a ghost), target and target_floor (the floor point straight
// above or below the target; with a target).
nlohmann::json picture_points(const mj::Arm& arm, const mj::RenderConfig& config, const mj::Camera& camera,
                              const std::optional<Vec3>& target_W);

void add_render_command(Registry& reg);

}  // namespace armkin::cli
