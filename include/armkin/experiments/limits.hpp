// The largest count each experiment accepts: one table, so that every flag, its error and the
// docs (docs/bad-input.md) agree. Each bound keeps a run's memory to tens of megabytes and its
// time to minutes on one core; anything larger is much likelier a typo than an intent.
#pragma once

#include <string>

#include "armkin/batch.hpp"
#include "armkin/chain.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/experiments/params.hpp"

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

// The rules every face calls (the CLI through the experiments, Python's Arm directly), each
// naming the parameter marked, so that each face spells it ("--threads", "threads").
// {threads} from 1 to kMaxThreads: "{threads} must be from 1 to 64, got 0" (check_count's words).
void check_threads(long long threads);
// The same words for a count too large for any integer type, given as its decimal text.
[[noreturn]] void refuse_threads(const std::string& text);
// The threads a batch of `items` runs on when none is asked for: every core (at most
// kMaxThreads) from kParallelFrom items, else 1 (below it, waking the workers costs more).
inline constexpr long kParallelFrom = 4096;
int default_threads(long long items);
// Each of the `count` coordinates of p_W (targets, m, three a row) within kMaxTargetM of the
// origin; "{target} is too far: ..." names the value (and its row, for more than one target).
void check_target_range(const double* p_W, long count, const std::string& name = "target");
// q (chain.dof() values) within the joint limits, a non-finite value counted outside:
// "{from_} elbow_flex = 2 is outside its limits [-1.69, 1.69]".
void check_joint_limits(const Chain& chain, const double* q, const std::string& name);
// An end-frame axis 0..2 and a finite, nonzero vector (parse_direction checks its text with it).
void check_direction(const IkDirection& d, const std::string& name = "direction");

// Memory sized by the input. The budget is half the machine's physical memory (the rest is left
// to everything else), or less when the address-space limit (RLIMIT_AS, `ulimit -v`) leaves less
// room above what the process has mapped now. Every size check calls check below.
struct MemoryBudget {
  double bytes = 0;
  const char* why = "";  // "half this machine's memory" or "the address-space limit (ulimit -v) ..."
};
MemoryBudget memory_budget();
// "1.5 GB", "640 MB".
std::string human_bytes(double bytes);

// A request over the budget, or one the allocator then refused (std::bad_alloc): a ParamError
// (the CLI exits 2 naming the flag; Python raises MemoryError naming the parameter).
class MemoryLimitError : public ParamError {
 public:
  using ParamError::ParamError;
};

// A scope that allocates `bytes` for a parameter. The constructor throws MemoryLimitError
// "HEAD X DETAIL, over the Y allowed (WHY)TAIL" when the budget cannot hold it; head names the
// parameter marked ("{voxel} 1e-05 m is too small: its grids need"). A std::bad_alloc thrown
// while the scope is alive is then blamed on it by out_of_memory(), also after the scope has
// been left by that exception (the record stays for the catch; a normal exit clears it).
class MemoryRequest {
 public:
  MemoryRequest(double bytes, std::string head, std::string detail = "", std::string tail = "");
  ~MemoryRequest();
  MemoryRequest(const MemoryRequest&) = delete;
  MemoryRequest& operator=(const MemoryRequest&) = delete;

 private:
  int exceptions_;
};
// The request of `count` items of `bytes_each` (a count flag's arrays), named by the flag
// marked: "{poses} 1000000 need 160 MB for their joint coordinates, over the ...".
MemoryRequest count_memory(const std::string& flag, long long count, double bytes_each, const std::string& what);
// A std::bad_alloc on this thread as a MemoryLimitError naming the request that asked for it
// ("... more than this process could allocate"), or the input in general when none is known.
MemoryLimitError out_of_memory();

}  // namespace armkin::experiments
