// render: a picture of the model at a pose, by MuJoCo's own renderer offscreen (the bridge:
// armkin/mujoco/render.hpp), written as a PNG through the one writer (armkin/files.hpp). The
// pieces the lesson's pictures share (the target, its rod and label, the picture's points) are
// here too.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/render.hpp"
#include "armkin/spatial.hpp"

namespace armkin::experiments {

struct PictureConfig {
  std::string model;  // empty: the embedded SO-101
  ChainSpec chain;
  std::vector<double> pose;                  // the chain's joint values (required)
  std::optional<std::vector<double>> ghost;  // a second pose, drawn translucent
  std::vector<std::string> frames;           // sites or bodies drawn as axis triads
  std::string camera;                        // "": the model's view; "fit"; or AZ,EL,DIST,X,Y,Z
  std::optional<Vec3> target;                // a marker, with a rod to the tool
  std::string size = "800x600";              // WxH pixels
  std::string out;                           // the PNG file (required)
};

struct PictureResult {
  std::string model, end_frame;
  std::vector<std::string> joints;
  mj::RenderConfig drawn;  // what was drawn: pose, ghost, frames, camera (set), size
  std::optional<Vec3> target;
  nlohmann::json points;   // picture_points
  std::string out;
};

// The fields' texts, parsed; ParamError names the parameter. A size WxH: two whole numbers of
// pixels, each from mj::kMinImageSide to mj::kMaxImageSide. A camera AZ,EL,DIST,X,Y,Z: MuJoCo's
// free camera, azimuth and elevation in degrees (elevation from -90 to 90, negative from above),
// distance in m (> 0), the point looked at in m. A pose: numbers, NaN and infinities included, so
// that the pose check can name the joint whose value is not finite.
std::pair<int, int> parse_image_size(const std::string& text, const std::string& name = "size");
mj::Camera parse_camera(const std::string& text, const std::string& name = "camera");
std::vector<double> parse_pose(const std::string& text, const std::string& name);
// What needs no model: the pose and the file given, the size and the camera readable.
void check_render_config(const PictureConfig& config);

// Checks everything that needs no model (ParamError naming the parameter), loads the model,
// checks the poses, frames and camera against it, draws and writes the PNG.
PictureResult run_render(const PictureConfig& config);
nlohmann::json to_json(const PictureResult& r);

// The render itself, for every picture (render, the lesson's, model-diff's): throws
// InputError(renderer_missing()) first when the build has no renderer.
mj::Image render_picture(const mj::Arm& arm, const mj::RenderConfig& config);

// The camera as JSON: azimuth_deg, elevation_deg, distance_m, lookat_m.
nlohmann::json camera_json(const mj::Camera& camera);

// What a picture of a settled arm against its target draws (render's target, the lesson's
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

template <class Config, class Result>
class Spec;  // armkin/experiments/framework/spec.hpp
const Spec<PictureConfig, PictureResult>& render_spec();  // src/experiments/render/spec.cpp

}  // namespace armkin::experiments
