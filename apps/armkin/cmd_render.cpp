// `armkin render`: parses the pose, the ghost, the frames, the camera and the size, renders
// offscreen (armkin/mujoco/render.hpp) and writes the PNG.
#include "cmd_render.hpp"

#include <fmt/format.h>

#include <cmath>

#include "armkin/fk.hpp"

#include "armkin/error.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/mujoco/png.hpp"
#include "file_io.hpp"

namespace armkin::cli {

mj::Image render_picture(const mj::Arm& arm, const mj::RenderConfig& config) {
  if (!mj::renderer_available()) throw InputError(mj::renderer_missing());
  return mj::render(arm.model.get(), arm.chain, config);
}

nlohmann::json camera_json(const mj::Camera& c) {
  return {{"azimuth_deg", c.azimuth_deg},
          {"elevation_deg", c.elevation_deg},
          {"distance_m", c.distance_m},
          {"lookat_m", {c.lookat_W[0], c.lookat_W[1], c.lookat_W[2]}}};
}

namespace {

Vec3 tool_of(const Chain& chain, const std::vector<double>& q) {
  FkWorkspace ws(chain);
  forward_kinematics(chain, q.data(), ws);
  return ws.p_WE;
}

}  // namespace

void add_target(mj::RenderConfig& c, const mj::Arm& arm, const Vec3& target, bool rod, bool label) {
  const mj::Rgba rgba = mj::marker_rgba(arm.model.get(), arm.chain, c.ghost_rgba);
  c.floor_alpha = std::min(c.floor_alpha, 0.6f);
  c.floor_reflection = false;
  c.markers.push_back({target, 0.008, rgba});
  if (!rod) return;
  const Vec3 tool = tool_of(arm.chain, c.q);
  const double gap = std::sqrt(std::pow(tool[0] - target[0], 2) + std::pow(tool[1] - target[1], 2) +
                               std::pow(tool[2] - target[2], 2));
  c.segments.push_back({target, tool, 0.0025, rgba});
  if (!label) return;
  // The label starts at its anchor and runs right: with the camera known, its anchor slides along
  // the rod towards the end drawn further left until the text (about 12 px a character in
  // MuJoCo's normal font at the 150 % scale the renderer uses) fits in the picture.
  const std::string text = fmt::format("{:.1f} mm", 1e3 * gap);
  Vec3 at{0.5 * (target[0] + tool[0]), 0.5 * (target[1] + tool[1]), 0.5 * (target[2] + tool[2])};
  if (c.camera) {
    const double text_px = 12.0 * static_cast<double>(text.size()) + 6;
    auto x_of = [&](const Vec3& p) {
      const auto px = mj::project(arm.model.get(), *c.camera, c.width, c.height, p);
      return px ? (*px)[0] : NAN;
    };
    const Vec3& left = x_of(target) < x_of(tool) ? target : tool;
    for (const double f : {0.5, 0.375, 0.25, 0.125, 0.0}) {
      const Vec3 p{left[0] + f * (target[0] + tool[0] - 2 * left[0]), left[1] + f * (target[1] + tool[1] - 2 * left[1]),
                   left[2] + f * (target[2] + tool[2] - 2 * left[2])};
      const double x = x_of(p);
      if (x >= 0 && x + text_px <= c.width) {
        at = p;
        break;
      }
    }
  }
  c.labels.push_back({at, text, rgba});
}

nlohmann::json picture_points(const mj::Arm& arm, const mj::RenderConfig& c, const mj::Camera& camera,
                              const std::optional<Vec3>& target) {
  auto pixel = [&](const Vec3& p) {
    const auto px = mj::project(arm.model.get(), camera, c.width, c.height, p);
    return px ? nlohmann::json{(*px)[0], (*px)[1]} : nlohmann::json(nullptr);
  };
  nlohmann::json j = nlohmann::json::object();
  j["tool"] = pixel(tool_of(arm.chain, c.q));
  if (c.ghost) j["ghost_tool"] = pixel(tool_of(arm.chain, *c.ghost));
  if (target) {
    j["target"] = pixel(*target);
    j["target_floor"] = pixel({(*target)[0], (*target)[1], mj::floor_height(arm.model.get(), c.floor)});
  }
  return j;
}

namespace {

struct RenderOptions {
  ChainOptions chain;
  std::string pose, ghost, frames, camera, target, size = "800x600", out;
  bool json = false;
};

int run_render(const RenderOptions& o) {
  // Every flag is checked before anything is loaded or drawn, the model's own checks next.
  mj::RenderConfig cfg;
  const ImageSize size = parse_size(o.size);
  cfg.width = size.width;
  cfg.height = size.height;
  cfg.q = parse_pose(o.pose, "--pose");
  if (!o.ghost.empty()) cfg.ghost = parse_pose(o.ghost, "--ghost");
  // "fit": the lesson's view, chosen from the poses once the model is loaded.
  const bool fit = o.camera == "fit";
  if (!o.camera.empty() && !fit) cfg.camera = parse_camera(o.camera);
  std::optional<Vec3> target;
  if (!o.target.empty()) {
    const auto v = parse_numbers(o.target, "--target", 3);  // three finite numbers
    target = Vec3{v[0], v[1], v[2]};
  }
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
  if (fit) {
    std::vector<std::vector<double>> poses{cfg.q};
    if (cfg.ghost) poses.push_back(*cfg.ghost);
    std::vector<Vec3> points;
    if (target)
      points = {*target, Vec3{(*target)[0], (*target)[1], mj::floor_height(arm.model.get(), cfg.floor)}};
    cfg.camera = mj::plane_camera(arm.model.get(), arm.chain, poses, points, cfg.width, cfg.height,
                                  mj::floor_height(arm.model.get(), cfg.floor));
  }
  const mj::Camera camera = cfg.camera ? *cfg.camera : mj::default_camera(arm.model.get(), arm.chain);
  cfg.camera = camera;
  if (target) add_target(cfg, arm, *target);  // with the camera: its label is kept inside the picture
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
                     {"target", target ? nlohmann::json{(*target)[0], (*target)[1], (*target)[2]} : nlohmann::json(nullptr)},
                     {"camera", camera_json(camera)},
                     {"points", picture_points(arm, cfg, camera, target)},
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
                  "(default: the model's view of the arm's workspace), or 'fit': straight at the arm's plane, the floor "
                  "edge-on, framing the poses and the target");
  sub->add_option("--target", o->target,
                  "a target X,Y,Z (m): drawn as a marker, with a rod to the tool labelled with its length");
  sub->add_option("--size", o->size, "picture size WxH in pixels, 16 to 4096 a side")->capture_default_str();
  sub->add_option("--out", o->out, "the PNG file to write")->required();
  sub->add_flag("--json", o->json, "print one JSON object");
  reg.on_run(sub, [o] { return run_render(*o); });
}

}  // namespace armkin::cli
