// render's run: the fields' texts parsed, the model's checks, the picture drawn and written.
#include <cerrno>
#include <cstdlib>

#include "armkin/error.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/experiments/render.hpp"
#include "armkin/files.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/mujoco/png.hpp"

namespace armkin::experiments {

std::pair<int, int> parse_image_size(const std::string& text, const std::string& name) {
  const std::string flag = param_mark(name);
  const auto x = text.find('x');
  auto whole = [](const std::string& t) {
    return !t.empty() && t.size() <= 6 && t.find_first_not_of("0123456789") == std::string::npos;
  };
  if (x == std::string::npos || !whole(text.substr(0, x)) || !whole(text.substr(x + 1)))
    throw ParamError(flag + " takes WxH in whole pixels (e.g. 800x600), got " + experiments::quoted(text));
  const std::pair<int, int> s{std::stoi(text.substr(0, x)), std::stoi(text.substr(x + 1))};
  for (const int v : {s.first, s.second})
    if (v < mj::kMinImageSide || v > mj::kMaxImageSide)
      throw ParamError(flag + ": each side must be from " + std::to_string(mj::kMinImageSide) + " to " +
                       std::to_string(mj::kMaxImageSide) + " pixels, got " + experiments::quoted(text));
  return s;
}

mj::Camera parse_camera(const std::string& text, const std::string& name) {
  const std::string flag = param_mark(name);
  const auto v = parse_numbers(text, name, 6);
  mj::Camera c{v[0], v[1], v[2], {v[3], v[4], v[5]}};
  if (c.elevation_deg < -90 || c.elevation_deg > 90)
    throw ParamError(flag + ": the elevation (the second number) must be from -90 to 90 degrees, got " +
                     experiments::quoted(split_names(text)[1]));
  if (!(c.distance_m > 0))
    throw ParamError(flag + ": the distance (the third number) must be > 0 m, got " + experiments::quoted(split_names(text)[2]));
  return c;
}

std::vector<double> parse_pose(const std::string& text, const std::string& name) {
  const std::string flag = param_mark(name);
  const std::vector<std::string> items = split_names(text);
  if (items.empty()) throw ParamError(flag + " needs the chain's joint values, got an empty list");
  if (items.size() > kMaxListEntries)
    throw ParamError(flag + " takes at most " + std::to_string(kMaxListEntries) + " numbers, got " +
                     std::to_string(items.size()));
  std::vector<double> out;
  for (const auto& item : items) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || item.find('\0') != std::string::npos)
      throw ParamError(flag + ": " + experiments::quoted(item) + " is not a number");
    out.push_back(v);
  }
  return out;
}

void check_render_config(const PictureConfig& c) {
  if (c.pose.empty()) throw ParamError("{pose} is required"_marks);
  if (c.out.empty()) throw ParamError("{out} is required"_marks);
  parse_image_size(c.size);
  if (!c.camera.empty() && c.camera != "fit") parse_camera(c.camera);
  for (const auto& f : c.frames)
    if (f.empty()) throw ParamError("{frames}: an empty name"_marks);
}

PictureResult run_render(const PictureConfig& c) {
  // Every value is checked before anything is loaded or drawn, the model's own checks next.
  check_render_config(c);
  mj::RenderConfig cfg;
  std::tie(cfg.width, cfg.height) = parse_image_size(c.size);
  cfg.q = c.pose;
  cfg.ghost = c.ghost;
  cfg.frames = c.frames;
  const bool fit = c.camera == "fit";  // the lesson's view, chosen from the poses once the model is loaded
  if (!c.camera.empty() && !fit) cfg.camera = parse_camera(c.camera);
  std::vector<InputFile> inputs;
  as_param([&] {
    inputs = model_input_files("{model}"_marks, c.model.empty() ? mj::default_model_path() : c.model);
    check_output_target(c.out, "{out}"_marks, inputs);
  });

  const mj::Arm arm = mj::load_arm(c.model, c.chain, {mj::ModelUse::kKinematics});
  of_param("pose", [&] { mj::check_pose(arm.chain, cfg.q); });
  if (cfg.ghost) of_param("ghost", [&] { mj::check_pose(arm.chain, *cfg.ghost); });
  of_param("frames", [&] { mj::check_frames(arm.model.get(), cfg.frames); });
  if (cfg.camera) of_param("camera", [&] { mj::check_camera(arm.model.get(), *cfg.camera); });
  if (fit) {
    std::vector<std::vector<double>> poses{cfg.q};
    if (cfg.ghost) poses.push_back(*cfg.ghost);
    std::vector<Vec3> points;
    if (c.target) points = {*c.target, Vec3{(*c.target)[0], (*c.target)[1], mj::floor_height(arm.model.get(), cfg.floor)}};
    cfg.camera = mj::plane_camera(arm.model.get(), arm.chain, poses, points, cfg.width, cfg.height,
                                  mj::floor_height(arm.model.get(), cfg.floor));
  }
  const mj::Camera camera = cfg.camera ? *cfg.camera : mj::default_camera(arm.model.get(), arm.chain);
  cfg.camera = camera;
  if (c.target) add_target(cfg, arm, *c.target);  // with the camera: its label is kept inside the picture
  const mj::Image img = render_picture(arm, cfg);
  as_param([&] { write_output_file(c.out, mj::encode_png(img), "{out}"_marks, inputs); });

  PictureResult r;
  r.model = arm.model_path;
  r.end_frame = arm.chain.end().name;
  r.joints = arm.chain.coord_names();
  r.points = picture_points(arm, cfg, camera, c.target);
  r.drawn = std::move(cfg);
  r.drawn.width = img.width;
  r.drawn.height = img.height;
  r.target = c.target;
  r.out = c.out;
  return r;
}

}  // namespace armkin::experiments
