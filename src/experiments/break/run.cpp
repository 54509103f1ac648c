// break's run: two chain offsets swapped, and the tip's disagreement over random poses.
#include <algorithm>
#include <cmath>

#include "armkin/error.hpp"
#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "armkin/stats.hpp"

namespace armkin::experiments {

namespace {

int offset_index(const Chain& chain, const std::string& name) {
  for (int i = 0; i < chain.num_link_offsets(); ++i)
    if (chain.link_offset(i).name == name) return i;
  return -1;
}

SwapResult measure_swap(const Chain& intact, int i, int j, const std::vector<double>& qs) {
  const Chain broken = swap_link_offsets(intact, i, j);
  FkWorkspace a(intact), b(broken);
  const int n = intact.dof();
  std::vector<double> gaps;
  gaps.reserve(qs.size() / std::max(n, 1));
  for (size_t k = 0; k + n <= qs.size(); k += n) {
    forward_kinematics(intact, qs.data() + k, a);
    forward_kinematics(broken, qs.data() + k, b);
    gaps.push_back(norm(sub(a.p_WE, b.p_WE)));
  }
  return {i, j, intact.link_offset(i).name, intact.link_offset(j).name, median(gaps), max_of(gaps)};
}

}  // namespace

BreakResult run_break(const BreakConfig& config) {
  check_count("{poses}"_marks, config.poses, kMaxPoses);
  mj::Arm arm = mj::load_arm(config.model, config.chain);
  const Chain& chain = arm.chain;

  BreakResult r;
  r.run = run_info(arm.model_path, chain, RunInfo::Items::kPoses, config.poses, config.seed);
  for (int i = 0; i < chain.num_link_offsets(); ++i) r.offsets.push_back(chain.link_offset(i).name);

  int i = 0, j = 0;
  if (config.swap) {
    i = (*config.swap)[0];
    j = (*config.swap)[1];
  } else {
    i = offset_index(chain, "upper_arm");
    j = offset_index(chain, "lower_arm");
    if (i < 0 || j < 0) {  // another arm: the two offsets before the end frame's
      i = std::max(0, chain.num_link_offsets() - 3);
      j = chain.num_link_offsets() - 2;
    }
  }
  // Validates the indices before any work; the library's message gets the option's name.
  try {
    swap_link_offsets(chain, i, j);
  } catch (const InputError& e) {
    throw ParamError(std::string("{swap}: "_marks) + e.what());
  }

  Rng rng(config.seed);
  const MemoryRequest memory = count_memory("{poses}"_marks, config.poses, 8.0 * chain.dof(), "for their joint coordinates");
  std::vector<double> qs(static_cast<size_t>(config.poses) * chain.dof());
  for (int k = 0; k < config.poses; ++k) sample_q(chain, rng, qs.data() + static_cast<size_t>(k) * chain.dof());

  r.swap = measure_swap(chain, i, j, qs);
  if (config.all_pairs) {
    for (int a = 0; a < chain.num_link_offsets(); ++a)
      for (int b = a + 1; b < chain.num_link_offsets(); ++b) r.pairs.push_back(measure_swap(chain, a, b, qs));
  }
  return r;
}

}  // namespace armkin::experiments
