// `armkin render`: parses the pose, the ghost, the frames, the camera and the size, renders
// offscreen (armkin/mujoco/render.hpp) and writes the PNG.
#include "cmd_render.hpp"

#include <fmt/format.h>

#include "armkin/error.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/mujoco/png.hpp"
#include "file_io.hpp"

namespace armkin::cli {

mj::Image render_picture(const mj::Arm& arm, const mj::RenderConfig& config) {
  if (!mj::renderer_available()) throw InputError(mj::renderer_missing());
  return mj::render(arm.model.get(), arm.chain, config);
}

namespace {

struct RenderOptions {
  ChainOptions chain;
  std::string pose, ghost, frames, camera, size = "800x600", out;
  bool json = false;
};

nlohmann::json camera_json(const mj::Camera& c) {
  return {{"azimuth_deg", c.azimuth_deg},
          {"elevation_deg", c.elevation_deg},
          {"distance_m", c.distance_m},
          {"lookat_m", {c.lookat_W[0], c.lookat_W[1], c.lookat_W[2]}}};
}

int run_render(const RenderOptions& o) {
  // Every flag is checked before anything is loaded or drawn, the model's own checks next.
  mj::RenderConfig cfg;
  const ImageSize size = parse_size(o.size);
  cfg.width = size.width;
  cfg.height = size.height;
  cfg.q = parse_pose(o.pose, "--pose");
  if (!o.ghost.empty()) cfg.ghost = parse_pose(o.ghost, "--ghost");
  if (!o.camera.empty()) cfg.camera = parse_camera(o.camera);
  cfg.frames = split_names(o.frames);
  for (const auto& f : cfg.frames)
    if (f.empty()) throw InputError("--frames: an empty name in '" + o.frames + "'");
  const std::vector<InputFile> inputs = model_inputs("--model", o.chain.model);
  check_output_target(o.out, "--out", inputs);
  if (!mj::renderer_available()) throw InputError(mj::renderer_missing());

  check_model(o.chain.model, mj::ModelUse::kKinematics);
  const mj::Arm arm = mj::load_arm(o.chain.model, o.chain.spec(), {mj::ModelUse::kKinematics});
  with_flag("--pose", [&] { mj::check_pose(arm.chain, cfg.q); });
  if (cfg.ghost) with_flag("--ghost", [&] { mj::check_pose(arm.chain, *cfg.ghost); });
  with_flag("--frames", [&] { mj::check_frames(arm.model.get(), cfg.frames); });
  if (cfg.camera) with_flag("--camera", [&] { mj::check_camera(arm.model.get(), *cfg.camera); });
  const mj::Camera camera = cfg.camera ? *cfg.camera : mj::default_camera(arm.model.get(), arm.chain);
  cfg.camera = camera;
  const mj::Image img = render_picture(arm, cfg);
  write_output_file(o.out, mj::encode_png(img), "--out", inputs);

  if (o.json) {
    nlohmann::json j{{"command", "render"},
                     {"model", arm.model_path},
                     {"end_frame", arm.chain.end().name},
                     {"joints", arm.chain.coord_names()},
                     {"pose", cfg.q},
                     {"ghost", cfg.ghost ? nlohmann::json(*cfg.ghost) : nlohmann::json(nullptr)},
                     {"frames", cfg.frames},
                     {"camera", camera_json(camera)},
                     {"width", img.width},
                     {"height", img.height},
                     {"out", o.out}};
    print_json(j);
    return 0;
  }
  fmt::print("render: {} at a pose, MuJoCo {}'s renderer offscreen (OSMesa)\n", arm.model_path, mj::version());
  fmt::print("  joints  {}\n", fmt::join(arm.chain.coord_names(), ", "));
  fmt::print("  pose    {}\n", fmt::join(cfg.q, ", "));
  if (cfg.ghost) fmt::print("  ghost   {} (translucent)\n", fmt::join(*cfg.ghost, ", "));
  if (!cfg.frames.empty()) fmt::print("  frames  {}\n", fmt::join(cfg.frames, ", "));
  fmt::print("  camera  azimuth {:g} deg, elevation {:g} deg, distance {:.3f} m, at ({:.3f}, {:.3f}, {:.3f}) m\n",
             camera.azimuth_deg, camera.elevation_deg, camera.distance_m, camera.lookat_W[0], camera.lookat_W[1],
             camera.lookat_W[2]);
  fmt::print("  wrote   {} ({} x {})\n", o.out, img.width, img.height);
  return 0;
}

}  // namespace

void add_render_command(Registry& reg) {
  auto* sub = reg.app->add_subcommand("render", "a picture of the model at a pose (MuJoCo's renderer, offscreen)");
  auto o = std::make_shared<RenderOptions>();
  add_chain_options(sub, o->chain);
  sub->add_option("--pose", o->pose, "the chain's joint values Q1,...,QN (rad or m), in the order of the joint list")
      ->required();
  sub->add_option("--ghost", o->ghost, "a second pose, drawn translucent");
  sub->add_option("--frames", o->frames, "sites or bodies to draw as axis triads (x red, y green, z blue)");
  sub->add_option("--camera", o->camera,
                  "free camera AZ,EL,DIST,X,Y,Z: azimuth and elevation in degrees, distance and the point looked at in m "
                  "(default: the model's view of the arm's workspace)");
  sub->add_option("--size", o->size, "picture size WxH in pixels, 16 to 4096 a side")->capture_default_str();
  sub->add_option("--out", o->out, "the PNG file to write")->required();
  sub->add_flag("--json", o->json, "print one JSON object");
  reg.on_run(sub, [o] { return run_render(*o); });
}

}  // namespace armkin::cli
