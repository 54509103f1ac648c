// render's spec: its fields (bound to PictureConfig) and its result's JSON.
#include <nlohmann/json.hpp>

#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/render.hpp"

namespace armkin::experiments {

nlohmann::json to_json(const PictureResult& r) {
  const mj::RenderConfig& d = r.drawn;
  return {{"command", "render"},
          {"model", r.model},
          {"end_frame", r.end_frame},
          {"joints", r.joints},
          {"pose", d.q},
          {"ghost", d.ghost ? nlohmann::json(*d.ghost) : nlohmann::json(nullptr)},
          {"frames", d.frames},
          {"target", r.target ? nlohmann::json{(*r.target)[0], (*r.target)[1], (*r.target)[2]} : nlohmann::json(nullptr)},
          {"camera", camera_json(*d.camera)},
          {"points", r.points},
          {"width", d.width},
          {"height", d.height},
          {"out", r.out}};
}

namespace {
// A pose's numbers, NaN and infinities included: the model's check names the joint.
FieldDecl<PictureConfig> pose_field(std::vector<double> PictureConfig::*pose, const char* name, const char* help) {
  return custom_field<PictureConfig>(Param{name, ArgKind::kNumbers, "", "", 0, 0, {}, help, "", true},
                                     [pose, name](const Args& args, PictureConfig& c) {
                                       if (args.given(name)) c.*pose = parse_pose(args.text(name), name);
                                     });
}
}  // namespace

const Spec<PictureConfig, PictureResult>& render_spec() {
  using C = PictureConfig;
  const Param ghost{"ghost", ArgKind::kNumbers, "", "", 0, 0, {}, "a second pose, drawn translucent", "", true};
  static const Spec<C, PictureResult> spec({
      .command = "render",
      .summary = "a picture of the model at a pose (MuJoCo's renderer, offscreen)",
      .fields = {pose_field(&C::pose, "pose",
                            "the chain's joint values Q1,...,QN (rad or m), in the order of the joint list (required)"),
                 custom_field<C>(ghost,
                                 [](const Args& args, C& c) {
                                   if (args.given("ghost")) c.ghost = parse_pose(args.text("ghost"), "ghost");
                                 }),
                 Field(&C::frames, "frames", "sites or bodies to draw as axis triads (x red, y green, z blue)").optional(),
                 Field(&C::camera, "camera",
                       "free camera AZ,EL,DIST,X,Y,Z: azimuth and elevation in degrees, distance and the point looked "
                       "at in m (default: the model's view of the arm's workspace), or 'fit': straight at the arm's "
                       "plane, the floor edge-on, framing the poses and the target")
                     .optional(),
                 Field(&C::target, "target", "a target X,Y,Z (m): drawn as a marker, with a rod to the tool labelled "
                                             "with its length")
                     .unit("m"),
                 Field(&C::size, "size", "picture size WxH in pixels, 16 to 4096 a side"),
                 Field(&C::out, "out", "the PNG file to write (required)").optional()},
      .run = run_render,
      .validate = [](const C& c, const Given&) { check_render_config(c); },
  });
  return spec;
}

}  // namespace armkin::experiments
