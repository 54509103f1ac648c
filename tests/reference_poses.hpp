// The tests' one loop over random poses against mj_kinematics: sample, run MuJoCo, compare.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"

namespace armkin::test {

// Calls each(q, ref) for poses coordinates sampled from sampled's ranges (Rng(seed)), ref being
// mj_kinematics of arm's model at q (arm.chain's frames); then expects MuJoCo to have warned of
// nothing. sampled is the chain under test, which has arm.chain's coordinates.
template <class Each>
void for_reference_poses(const mj::Arm& arm, const Chain& sampled, uint64_t seed, int poses, Each&& each) {
  auto d = mj::make_data(arm.model.get());
  mj::ReferencePose ref;
  Rng rng(seed);
  std::vector<double> q(sampled.dof());
  for (int k = 0; k < poses; ++k) {
    sample_q(sampled, rng, q.data());
    mj::reference(arm.model.get(), d.get(), arm.chain, q.data(), false, ref);
    each(q.data(), ref);
  }
  EXPECT_EQ(mj::warning_count(d.get()), 0);
}

}  // namespace armkin::test
