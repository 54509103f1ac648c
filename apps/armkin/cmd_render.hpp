// `armkin render`: a picture of the model at a pose, by MuJoCo's own renderer, offscreen.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "armkin/experiments/render.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/mujoco/render.hpp"
#include "cli.hpp"

namespace armkin::cli {

// What every picture shares (armkin/experiments/render.hpp), for the commands that draw (render,
// lesson, model-diff --render): render_picture, camera_json, add_target and picture_points.
using experiments::add_target;
using experiments::camera_json;
using experiments::picture_points;
using experiments::render_picture;

void add_render_command(Registry& reg);

}  // namespace armkin::cli
