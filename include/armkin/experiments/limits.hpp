// The largest count each experiment accepts: one table, so that every flag, its error and the
// docs (docs/bad-input.md) agree. Each bound keeps a run's memory to tens of megabytes and its
// time to minutes on one core; anything larger is much likelier a typo than an intent.
#pragma once

#include <string>

#include "armkin/batch.hpp"

namespace armkin::experiments {

constexpr int kMaxPoses = 1'000'000;        // fk-diff, break, jacobian-diff, rank --poses
constexpr int kMaxSweepPoses = 100'000;     // eps-sweep --poses (each pose is run at every step)
constexpr int kMaxEpsSteps = 100;           // eps-sweep --eps entries
constexpr int kMaxIkTargets = 100'000;      // ik --targets (and --compare-kdl)
constexpr int kMaxSettleTargets = 10'000;   // settle, kp-sweep, ladder --targets (physics per pose)
constexpr int kMaxKpList = 100;             // kp-sweep --kp-list entries
constexpr int kMaxBenchCount = 1'000'000;   // bench --poses, --targets and its repetitions
constexpr long long kMaxWorkspaceSamples = 10'000'000'000LL;  // workspace --samples (1e10: minutes on 2 cores)
constexpr int kMaxThreads = kMaxBatchThreads;  // workspace --threads, and every batch (armkin/batch.hpp)

// Throws ParamError "{name} must be from 1 to MAX, got VALUE" unless 1 <= value <= max (`flag` is
// the parameter marked in braces, "{poses}"; armkin/experiments/params.hpp).
void check_count(const std::string& flag, long long value, long long max);

}  // namespace armkin::experiments
