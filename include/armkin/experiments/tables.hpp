// Each experiment's table as text, written into a buffer, never printed: the CLI prints it
// (`armkin <command>`), the lesson's report shows the very same text (lesson/report.hpp).
#pragma once

#include <fmt/format.h>

#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/settle.hpp"
#include "armkin/experiments/workspace.hpp"

namespace armkin::experiments {

// per_body: the MuJoCo-order kernel's gaps body by body at the worst pose.
void print_table(const FkDiffResult& r, fmt::memory_buffer& out, bool per_body);
void print_table(const BreakResult& r, fmt::memory_buffer& out);
void print_table(const IkSingleResult& r, fmt::memory_buffer& out);
void print_table(const IkBatchResult& r, fmt::memory_buffer& out);
void print_table(const IkCompareResult& r, fmt::memory_buffer& out);
void print_table(const JacobianDiffResult& r, fmt::memory_buffer& out);
void print_table(const EpsSweepResult& r, fmt::memory_buffer& out);
void print_table(const RankResult& r, fmt::memory_buffer& out);
// per_pose: list predicted against measured for every free-space pose.
void print_table(const SettleResult& r, fmt::memory_buffer& out, bool per_pose = false);
void print_table(const KpSweepResult& r, fmt::memory_buffer& out);
void print_table(const LadderResult& r, fmt::memory_buffer& out);
// timing: the wall-clock seconds (not deterministic).
void print_table(const WorkspaceResult& r, fmt::memory_buffer& out, bool timing = false);

}  // namespace armkin::experiments
