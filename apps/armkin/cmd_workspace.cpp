// workspace: joint space sampled within the limits, the tool point binned into voxels; reachable,
// usable and dexterous volumes with their convergence, the reach envelope, and two SVG heat maps.
#include "cmd_workspace.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "armkin/error.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/limits.hpp"
#include "cli.hpp"
#include "declared.hpp"
#include "emit.hpp"
#include "file_io.hpp"
#include "progress.hpp"
#include "armkin/experiments/figures/svg.hpp"

namespace armkin::cli {

namespace {

// What --out DIR holds: the top view, then the side view.
constexpr const char* kWorkspaceFiles[] = {"workspace_top.svg", "workspace_side.svg"};

}  // namespace

void add_workspace_command(Registry& reg) {
  const auto& spec = experiments::workspace_spec();
  const auto [sub, args, opts, options] = add_declared_subcommand(reg, spec.params());
  // Not a parameter of the experiment: where the CLI writes its pictures.
  auto out = std::make_shared<std::string>();
  sub->add_option("--out", *out, "write workspace_top.svg and workspace_side.svg into this directory");
  add_json_flag(sub, *opts);
  reg.on_run(sub, [=, &spec] {
    opts->apply(*args);
    experiments::WorkspaceConfig cfg = spec.config(*args);
    cfg.maps = !out->empty();  // the maps are counted for the pictures only
    const bool timing = cfg.timing;
    const std::filesystem::path out_dir = out->empty() ? std::filesystem::path() : prepare_out_dir("--out", *out);
    std::vector<InputFile> inputs;
    if (!out->empty()) {
      inputs = model_inputs("--model", opts->chain.model);
      for (const char* file : kWorkspaceFiles) check_output_target(out_dir / file, "--out", inputs);
    }
    const experiments::WorkspaceResult r = [&cfg] {
      Progress progress;  // the one progress display: silent unless stderr is a terminal; gone before the output
      cfg.progress = [&progress](int64_t done, int64_t total) { progress.done("workspace", done, total); };
      experiments::WorkspaceResult result = experiments::run_workspace(cfg);
      cfg.progress = nullptr;
      return result;
    }();
    if (!out->empty()) {
      write_output_file(out_dir / kWorkspaceFiles[0], svg::as_file(svg::workspace_top(r)), "--out", inputs);
      write_output_file(out_dir / kWorkspaceFiles[1], svg::as_file(svg::workspace_side(r)), "--out", inputs);
    }
    if (opts->json)
      print_json(to_json(r, timing));
    else
      print_text([&](fmt::memory_buffer& o) { print_table(r, o, timing); });
    return 0;
  });
}

}  // namespace armkin::cli
