// What every picture shares (render's, the lesson's, model-diff's): the render itself, the camera
// as JSON, the target with its rod and label, and the picture's named points.
#include <cmath>

#include "armkin/error.hpp"
#include "armkin/experiments/render.hpp"
#include "armkin/fk.hpp"
#include "armkin/text.hpp"

namespace armkin::experiments {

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
  const std::string text = format_number("%.1f mm", 1e3 * gap);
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

}  // namespace armkin::experiments
