// workspace: joint space sampled within the limits, the tool point binned into voxels; reachable,
// usable and dexterous volumes with their convergence, the reach envelope, and two SVG heat maps.
#include "cmd_workspace.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "armkin/error.hpp"
#include "armkin/experiments/limits.hpp"
#include "cli.hpp"
#include "declared.hpp"
#include "emit.hpp"
#include "svg.hpp"

namespace armkin::cli {

namespace {

const char* kAxisNames[] = {"x", "y", "z"};


// A colour ramp from dark blue through teal to yellow for t in [0, 1].
std::string ramp(double t) {
  static const double stops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  int c[3];
  for (int k = 0; k < 3; ++k) c[k] = static_cast<int>(std::lround(stops[i][k] + f * (stops[i + 1][k] - stops[i][k])));
  return fmt::format("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]);
}

// One view: counts[(row) * nx + col] over a grid of nx columns (x) and nrows rows (y or z).
std::string heat_map(const experiments::WorkspaceResult& r, bool top) {
  const std::vector<uint32_t>& counts = top ? r.top : r.side;
  const std::vector<uint32_t>& usable = top ? r.top_usable : r.side_usable;
  const int nx = r.nx, nrows = top ? r.ny : r.nz;
  const int row_axis = top ? 1 : 2;
  // Crop to the cells with samples, then merge cells so that the map is at most 120 cells wide.
  int c0 = nx, c1 = -1, r0 = nrows, r1 = -1;
  for (int j = 0; j < nrows; ++j)
    for (int i = 0; i < nx; ++i)
      if (counts[static_cast<size_t>(j) * nx + i]) {
        c0 = std::min(c0, i), c1 = std::max(c1, i), r0 = std::min(r0, j), r1 = std::max(r1, j);
      }
  if (c1 < 0) c0 = r0 = 0, c1 = nx - 1, r1 = nrows - 1;
  const int merge = std::max(1, (std::max(c1 - c0, r1 - r0) + 1 + 119) / 120);
  const int w = (c1 - c0) / merge + 1, h = (r1 - r0) / merge + 1;
  std::vector<double> cell(static_cast<size_t>(w) * h, 0), cell_usable(cell.size(), 0);
  for (int j = r0; j <= r1; ++j)
    for (int i = c0; i <= c1; ++i) {
      const size_t at = static_cast<size_t>((j - r0) / merge) * w + (i - c0) / merge;
      cell[at] += counts[static_cast<size_t>(j) * nx + i];
      cell_usable[at] += usable[static_cast<size_t>(j) * nx + i];
    }
  const double peak = *std::max_element(cell.begin(), cell.end());
  const double px = std::max(2.0, std::floor(480.0 / std::max(w, h)));
  const double left = 60, topm = 40, W = left + w * px + 150, H = topm + h * px + 50;
  const double m_per_cell = merge * r.voxel;
  const double x_min = r.origin[0] + c0 * r.voxel, row_min = r.origin[row_axis] + r0 * r.voxel;
  // World (x, row coordinate) to pixels; rows grow upwards.
  auto X = [&](double x) { return left + (x - x_min) / m_per_cell * px; };
  auto Y = [&](double v) { return topm + h * px - (v - row_min) / m_per_cell * px; };
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n",
      W, H, W, H);
  s += fmt::format("<rect width=\"{:.0f}\" height=\"{:.0f}\" fill=\"white\"/>\n", W, H);
  s += fmt::format("<text x=\"{}\" y=\"20\" font-size=\"14\">{}</text>\n", left,
                   svg::escape(fmt::format("{} view (x, {}): tool-point samples per cell, {:.0f} mm cells, {} samples",
                                           top ? "top" : "side", top ? "y" : "z", m_per_cell * 1000,
                                           r.samples)));
  s += "<g class=\"data\">\n";  // the heat map's cells (the lesson report's figure check counts them)
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const double c = cell[static_cast<size_t>(j) * w + i];
      if (c <= 0) continue;
      const double t = std::log1p(c) / std::log1p(peak);
      s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\"/>\n",
                       left + i * px, topm + (h - 1 - j) * px, px, px, ramp(t));
    }
  s += "</g>\n";
  if (r.usable_checked) {  // usable cells: a light overlay
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        if (cell_usable[static_cast<size_t>(j) * w + i] > 0)
          s += fmt::format(
              "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"#ffffff\" "
              "stroke-opacity=\"0.55\" stroke-width=\"0.6\"/>\n",
              left + i * px, topm + (h - 1 - j) * px, px, px);
  }
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" stroke=\"#444\"/>\n",
                   left, topm, w * px, h * px);
  // The floor (side view) and the base.
  if (!top) {
    const double fy = Y(r.floor_z);
    s += fmt::format("<line x1=\"{}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#8b4513\" stroke-width=\"2\"/>\n",
                     left, fy, left + w * px, fy);
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#8b4513\">floor z = {:.3f} m</text>\n", left + 4, fy - 4,
                     r.floor_z);
    s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#888\" stroke=\"black\"/>\n",
                     X(r.base_W[0]) - 0.02 / m_per_cell * px, Y(r.base_W[2]), 0.04 / m_per_cell * px,
                     std::max(1.0, Y(r.floor_z) - Y(r.base_W[2])));
  } else {
    s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"#888\" stroke=\"black\"/>\n",
                     X(r.base_W[0]), Y(r.base_W[1]), std::max(3.0, 0.02 / m_per_cell * px));
  }
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">base</text>\n",
                   X(r.base_W[0]) + 6, (top ? Y(r.base_W[1]) : Y(r.base_W[2])) - 6);
  // The lesson's IK targets.
  for (size_t k = 0; k < r.targets.size(); ++k) {
    const Vec3& t = r.targets[k];
    s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"2.5\" fill=\"{}\" stroke=\"black\" stroke-width=\"0.4\"/>\n",
                     X(t[0]), Y(t[row_axis]), r.target_below_floor[k] ? "#e41a1c" : "#ffffff");
  }
  // Axes: ticks every 0.1 m.
  for (double v = std::ceil(x_min * 10) / 10; v <= x_min + w * m_per_cell + 1e-9; v += 0.1)
    s += fmt::format("<text class=\"tick\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:.1f}</text>\n", X(v), topm + h * px + 16, v);
  for (double v = std::ceil(row_min * 10) / 10; v <= row_min + h * m_per_cell + 1e-9; v += 0.1)
    s += fmt::format("<text class=\"tick\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{:.1f}</text>\n", left - 4, Y(v) + 4, v);
  s += fmt::format("<text class=\"axis-title\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">x, m</text>\n", left + w * px / 2,
                   topm + h * px + 34);
  s += fmt::format("<text class=\"axis-title\" x=\"14\" y=\"{:.1f}\" transform=\"rotate(-90 14 {:.1f})\" text-anchor=\"middle\">{}, m</text>\n",
                   topm + h * px / 2, topm + h * px / 2, top ? "y" : "z");
  // Legend.
  const double lx = left + w * px + 14;
  for (int k = 0; k < 5; ++k)
    s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"14\" height=\"14\" fill=\"{}\"/>\n", lx, topm + k * 16,
                     ramp(1 - k / 4.0));
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{:.0f} samples</text>\n", lx + 18, topm + 11, peak);
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">1 (log scale)</text>\n", lx + 18, topm + 4 * 16 + 11);
  double ly = topm + 5 * 16 + 14;
  if (r.usable_checked) {
    s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"14\" height=\"14\" fill=\"#3b528b\" stroke=\"white\"/>\n", lx, ly);
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">usable</text>\n", lx + 18, ly + 11);
    ly += 20;
  }
  s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"#ffffff\" stroke=\"black\"/>\n", lx + 7, ly + 7);
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">IK target, above floor</text>\n", lx + 18, ly + 11);
  ly += 18;
  s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"#e41a1c\" stroke=\"black\"/>\n", lx + 7, ly + 7);
  s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">below floor</text>\n", lx + 18, ly + 11);
  s += "</svg>\n";
  return s;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  // Written beside, then renamed: a reader never sees half a file.
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw InputError("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

std::string workspace_svg_top(const experiments::WorkspaceResult& r) { return heat_map(r, true); }
std::string workspace_svg_side(const experiments::WorkspaceResult& r) { return heat_map(r, false); }

void print_table(const experiments::WorkspaceResult& r, fmt::memory_buffer& out, bool timing) {
  fmt::format_to(std::back_inserter(out), "workspace: tool point of {} over {} samples within the joint limits (seed {})\n", r.run.end_frame,
             r.samples, r.seed);
  fmt::format_to(std::back_inserter(out), "  model      {}\n", r.run.model);
  fmt::format_to(std::back_inserter(out), "  voxels     {:.1f} mm, grid {} x {} x {} ({:.0f} MB)\n", r.voxel * 1000, r.nx, r.ny, r.nz,
             r.memory_bytes / 1e6);
  fmt::format_to(std::back_inserter(out), "\n  {:<34} {:>10} {:>10} {:>10} {:>14}\n", "volume, litres", "1/4", "1/2", "all", "1/2 -> all");
  const auto row = [&](const std::string& name, const experiments::WorkspaceVolumes& v) {
    fmt::format_to(std::back_inserter(out), "  {:<34} {:>10.3f} {:>10.3f} {:>10.3f} {:>13.2f}%\n", name, v.quarter, v.half, v.all, 100 * v.change());
  };
  row("reachable", r.reachable);
  if (r.usable_checked) row("usable (above the floor)", r.usable);
  if (r.direction_checked)
    row(fmt::format("dexterous ({} within {:g} deg of {:g},{:g},{:g})", kAxisNames[r.axis], r.cone_deg,
                    r.direction_W[0], r.direction_W[1], r.direction_W[2]),
        r.dexterous);
  if (r.usable_checked)
    fmt::format_to(std::back_inserter(out), "\n  usable fraction  {:.1f}% of the reachable volume ({:.1f}% of the samples; {} arm geoms checked "
               "against the floor at z = {:g} m)\n",
               100 * r.usable_fraction(), 100.0 * r.usable_samples / r.samples, r.arm_geoms, r.floor_z);
  const auto note = [&](const std::string& name, const experiments::WorkspaceVolumes& v) {
    if (!v.converged())
      fmt::format_to(std::back_inserter(out), "  NOTE: the {} volume has not converged to 2 % (it changed {:.2f}% from 1/2 to all the samples)\n",
                 name, 100 * v.change());
  };
  fmt::format_to(std::back_inserter(out), "\n");
  note("reachable", r.reachable);
  if (r.usable_checked) note("usable", r.usable);
  if (r.direction_checked) note("dexterous", r.dexterous);
  fmt::format_to(std::back_inserter(out), "  reach envelope: farthest tool point from the base's vertical axis, per height (every 5 cm)\n");
  fmt::format_to(std::back_inserter(out), "  {:>10} {:>10}\n", "z, m", "r, m");
  double next = -1e9;
  for (size_t k = 0; k < r.envelope_z.size(); ++k) {
    if (!std::isfinite(r.envelope_r[k]) || r.envelope_z[k] < next) continue;
    fmt::format_to(std::back_inserter(out), "  {:>10.3f} {:>10.3f}\n", r.envelope_z[k], r.envelope_r[k]);
    next = r.envelope_z[k] + 0.05 - 1e-9;
  }
  int below = 0;
  for (unsigned char b : r.target_below_floor) below += b;
  fmt::format_to(std::back_inserter(out), "  the lesson's {} IK targets: {} below the floor\n", r.targets.size(), below);
  if (timing)  // wall clock: not deterministic, so only when asked for
    fmt::format_to(std::back_inserter(out), "  time       {:.2f} s, {:.1f} M samples/s on {} threads\n", r.seconds,
                   1e-6 * r.samples / r.seconds, r.threads);
}

void add_workspace_command(Registry& reg) {
  const auto& decl = experiments::workspace_params();
  auto* sub = reg.app->add_subcommand(decl.command, decl.help);
  auto args = std::make_shared<experiments::Args>(decl);
  auto opts = add_command_options(sub);
  add_declared_options(sub, args);
  // Not a parameter of the experiment: where the CLI writes its pictures.
  auto out = std::make_shared<std::string>();
  sub->add_option("--out", *out, "write workspace_top.svg and workspace_side.svg into this directory");
  add_json_flag(sub, *opts);
  reg.on_run(sub, [=] {
    opts->apply(*args);
    experiments::WorkspaceConfig cfg = experiments::workspace_config(*args);
    const bool timing = args->flag("timing");
    if (!out->empty() && !std::filesystem::is_directory(*out))
      throw InputError("--out " + *out + " is not a directory");
    if (isatty(2)) {
      auto t0 = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
      cfg.progress = [t0](int64_t done, int64_t total) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - *t0).count();
        std::cerr << fmt::format("\r  workspace {:5.1f}%  {:.3g} of {:.3g} samples, {:.1f} M samples/s   ",
                                 100.0 * done / total, static_cast<double>(done), static_cast<double>(total),
                                 s > 0 ? 1e-6 * done / s : 0.0)
                  << (done >= total ? "\n" : "") << std::flush;
      };
    }
    const auto r = experiments::run_workspace(cfg);
    if (!out->empty()) {
      write_file(std::filesystem::path(*out) / "workspace_top.svg", svg::as_file(workspace_svg_top(r)));
      write_file(std::filesystem::path(*out) / "workspace_side.svg", svg::as_file(workspace_svg_side(r)));
    }
    if (opts->json)
      print_json(to_json(r, timing));
    else
      print_text([&](fmt::memory_buffer& o) { print_table(r, o, timing); });
    return 0;
  });
}

}  // namespace armkin::cli
