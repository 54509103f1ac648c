// workspace: joint space sampled within the limits, the tool point binned into voxels; reachable,
// usable and dexterous volumes with their convergence, the reach envelope, and two SVG heat maps.
#include "cmd_workspace.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "armkin/error.hpp"
#include "armkin/experiments/framework/spec.hpp"
#include "armkin/experiments/limits.hpp"
#include "cli.hpp"
#include "declared.hpp"
#include "emit.hpp"
#include "progress.hpp"

namespace armkin::cli {

void add_workspace_command(Registry& reg) {
  const auto& spec = experiments::workspace_spec();
  add_spec_command(reg, spec, [&spec](experiments::WorkspaceConfig cfg, const CommandOptions& opts, const experiments::Args&) {
    const bool timing = cfg.timing;
    const experiments::WorkspaceResult r = [&cfg, &spec] {
      Progress progress;  // the one progress display: silent unless stderr is a terminal; gone before the output
      cfg.progress = [&progress](int64_t done, int64_t total) { progress.done("workspace", done, total); };
      experiments::WorkspaceResult result = spec.run(cfg);  // out's folder and files checked first
      cfg.progress = nullptr;
      return result;
    }();
    return emit_json_or_table(opts.json, to_json(r, timing), [&](fmt::memory_buffer& o) { print_table(r, o, timing); });
  });
}

}  // namespace armkin::cli
