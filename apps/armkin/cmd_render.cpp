// `armkin render`: the declared experiment (armkin/experiments/render.hpp) and its table.
#include "cmd_render.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "armkin/experiments/framework/spec.hpp"
#include "declared.hpp"

namespace armkin::cli {

namespace {

void print_table(const experiments::PictureResult& r, fmt::memory_buffer& out) {
  const mj::RenderConfig& d = r.drawn;
  const mj::Camera& camera = *d.camera;
  auto line = [&out](const std::string& s) { out.append(s); };
  line(fmt::format("render: {} at a pose, MuJoCo {}'s renderer offscreen (OSMesa)\n", r.model, mj::version()));
  line(fmt::format("  joints  {}\n", fmt::join(r.joints, ", ")));
  line(fmt::format("  pose    {}\n", fmt::join(d.q, ", ")));
  if (d.ghost) line(fmt::format("  ghost   {} (translucent)\n", fmt::join(*d.ghost, ", ")));
  if (!d.frames.empty()) line(fmt::format("  frames  {}\n", fmt::join(d.frames, ", ")));
  line(fmt::format("  camera  azimuth {:g} deg, elevation {:g} deg, distance {:.3f} m, at ({:.3f}, {:.3f}, {:.3f}) m\n",
                   camera.azimuth_deg, camera.elevation_deg, camera.distance_m, camera.lookat_W[0], camera.lookat_W[1],
                   camera.lookat_W[2]));
  line(fmt::format("  wrote   {} ({} x {})\n", r.out, d.width, d.height));
}

}  // namespace

void add_render_command(Registry& reg) {
  const auto& spec = experiments::render_spec();
  add_spec_command(reg, spec, [&spec](const experiments::PictureConfig& c, const CommandOptions& opts, const experiments::Args&) {
    const experiments::PictureResult r = spec.run(c);
    return emit_json_or_table(opts.json, to_json(r), [&](fmt::memory_buffer& out) { print_table(r, out); });
  });
}

}  // namespace armkin::cli
