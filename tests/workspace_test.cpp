// workspace_map: the same map for any thread count, volumes that nest as they must, and a chain
// whose workspace is known exactly.
#include "armkin/experiments/workspace.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <system_error>
#include <thread>

#include "armkin/error.hpp"
#include "armkin/mujoco/model.hpp"
#include "core/batch_testing.hpp"
#include "mujoco_fixture.hpp"
#include "threads.hpp"

namespace armkin::experiments {
namespace {

WorkspaceConfig small(int64_t samples, int threads) {
  WorkspaceConfig c;
  c.samples = samples;
  c.voxel = 0.02;
  c.usable = true;
  c.direction = true;
  c.direction_W = {0, 0, -1};
  c.cone_deg = 30;
  c.threads = threads;
  c.ik_targets = 20;
  c.maps = true;
  return c;
}

TEST(Workspace, SameMapForAnyThreadCountAndNestedVolumes) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  // An odd count: the 1/4 and 1/2 boundaries fall inside blocks of samples.
  const WorkspaceResult a = workspace_map(arm.chain, arm.arrays, small(50001, 1));
  // Blocks go to whichever pool thread is free: the maps are the same on 1, 2 and 3 threads.
  for (const int threads : {2, 3}) {
    const WorkspaceResult b = workspace_map(arm.chain, arm.arrays, small(50001, threads));
    EXPECT_EQ(a.grid, b.grid);
    EXPECT_EQ(a.top, b.top);
    EXPECT_EQ(a.side, b.side);
    EXPECT_EQ(a.top_usable, b.top_usable);
    EXPECT_EQ(a.side_usable, b.side_usable);
    EXPECT_EQ(a.reachable.quarter, b.reachable.quarter);
    EXPECT_EQ(a.usable.half, b.usable.half);
    EXPECT_EQ(a.dexterous.all, b.dexterous.all);
    EXPECT_EQ(a.usable_samples, b.usable_samples);
    EXPECT_EQ(a.dexterous_samples, b.dexterous_samples);
    for (int iz = 0; iz < a.nz; ++iz) {
      if (std::isfinite(a.envelope_r[iz]) || std::isfinite(b.envelope_r[iz])) {
        EXPECT_EQ(a.envelope_r[iz], b.envelope_r[iz]) << iz;
      }
    }
  }
  // The byte grid holds as many reached voxels as the volume counts (the grid's rows are not whole
  // words of the bitmaps: 47 voxels a side), and the envelope is each layer's farthest reached
  // voxel centre from the base's vertical axis, as a visit of every voxel finds it.
  int64_t reached = 0, usable = 0, dexterous = 0;
  for (uint8_t f : a.grid) {
    reached += (f & WorkspaceResult::kReached) != 0;
    usable += (f & WorkspaceResult::kUsable) != 0;
    dexterous += (f & WorkspaceResult::kDexterous) != 0;
  }
  const double litres = a.voxel * a.voxel * a.voxel * 1000;
  EXPECT_NEAR(reached * litres, a.reachable.all, 1e-9);
  EXPECT_NEAR(usable * litres, a.usable.all, 1e-9);
  EXPECT_NEAR(dexterous * litres, a.dexterous.all, 1e-9);
  EXPECT_GT(dexterous, 0);
  EXPECT_NE(a.nx % 64, 0);
  for (int iz = 0; iz < a.nz; ++iz) {
    double best = -1;
    for (int iy = 0; iy < a.ny; ++iy)
      for (int ix = 0; ix < a.nx; ++ix)
        if (a.grid[(static_cast<size_t>(iz) * a.ny + iy) * a.nx + ix] & WorkspaceResult::kReached) {
          const double x = a.origin[0] + (ix + 0.5) * a.voxel - a.base_W[0];
          const double y = a.origin[1] + (iy + 0.5) * a.voxel - a.base_W[1];
          best = std::max(best, std::sqrt(x * x + y * y));
        }
    if (best < 0) {
      EXPECT_TRUE(std::isnan(a.envelope_r[iz])) << iz;
    } else {
      EXPECT_EQ(a.envelope_r[iz], best) << iz;
    }
  }
  uint64_t total = 0;
  for (uint32_t c : a.top) total += c;
  EXPECT_EQ(total, 50001u);  // every sample binned
  for (const WorkspaceVolumes* v : {&a.reachable, &a.usable, &a.dexterous}) {
    EXPECT_LE(v->quarter, v->half);
    EXPECT_LE(v->half, v->all);
  }
  EXPECT_GT(a.dexterous.all, 0);
  EXPECT_LT(a.usable.all, a.reachable.all);
  EXPECT_LT(a.dexterous.all, a.reachable.all);
  for (uint8_t f : a.grid) {  // usable and dexterous voxels are reached voxels
    if (f & (WorkspaceResult::kUsable | WorkspaceResult::kDexterous)) {
      EXPECT_TRUE(f & WorkspaceResult::kReached);
    }
  }
  // The SO-101's base stands on the floor: below it nothing is usable, and the arm reaches there.
  EXPECT_NEAR(a.floor_z, 0.0, 0);
  for (int iz = 0; iz < a.nz; ++iz) {
    if (a.origin[2] + (iz + 1) * a.voxel > a.floor_z) break;
    for (int i = 0; i < a.nx * a.ny; ++i) EXPECT_FALSE(a.grid[static_cast<size_t>(iz) * a.nx * a.ny + i] & WorkspaceResult::kUsable);
  }
  EXPECT_GT(a.reachable.all, a.usable.all + 1.0);  // litres below the floor
  // A cone of 180 degrees holds every direction: dexterous = reachable.
  WorkspaceConfig wide = small(20000, 2);
  wide.cone_deg = 180;
  const WorkspaceResult w = workspace_map(arm.chain, arm.arrays, wide);
  EXPECT_EQ(w.dexterous.all, w.reachable.all);
}

TEST(Workspace, WithoutTheMapsTheSameVolumesAndGridAndNoMaps) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  const WorkspaceResult with = workspace_map(arm.chain, arm.arrays, small(30001, 2));
  WorkspaceConfig c = small(30001, 2);
  c.maps = false;
  const WorkspaceResult without = workspace_map(arm.chain, arm.arrays, c);
  EXPECT_EQ(with.grid, without.grid);
  EXPECT_EQ(with.reachable.all, without.reachable.all);
  EXPECT_EQ(with.usable.half, without.usable.half);
  EXPECT_EQ(with.dexterous.all, without.dexterous.all);
  EXPECT_EQ(with.usable_samples, without.usable_samples);
  EXPECT_FALSE(with.top.empty());
  EXPECT_FALSE(with.side_usable.empty());
  EXPECT_TRUE(without.top.empty() && without.side.empty() && without.top_usable.empty() && without.side_usable.empty());
  EXPECT_LT(without.memory_bytes, with.memory_bytes);
}

// One slide along x through [0, 0.1] m, the tool point at the body's origin: a reach of 0.1 m.
struct SlideArm {
  mj::ModelPtr model = test::load_xml(R"(<mujoco><worldbody><body pos="0.003 0.004 0.2">
      <joint name="s" type="slide" axis="1 0 0" range="0 0.1" limited="true"/>
      <geom type="sphere" size="0.01"/><site name="tip" pos="0 0 0"/></body></worldbody></mujoco>)");
  KinematicArrays arrays = mj::kinematic_arrays(model.get());
  Chain chain = extract_chain(arrays, {"tip", "", {}});
  // 20000 samples, no IK targets.
  static WorkspaceConfig config(double voxel) {
    WorkspaceConfig c;
    c.samples = 20000;
    c.voxel = voxel;
    c.ik_targets = 0;
    return c;
  }
  WorkspaceResult map(const WorkspaceConfig& c) const { return workspace_map(chain, arrays, c); }
};

TEST(Workspace, SlideArmReachesALineOfVoxels) {
  // The tool points fill a segment 0.1 m long, so 10 or 11 voxels of 1 cm (depending on where the
  // grid's edges fall), and nothing else.
  const SlideArm slide;
  WorkspaceConfig c = SlideArm::config(0.01);
  const WorkspaceResult r = slide.map(c);
  const double voxels = r.reachable.all / (1e3 * c.voxel * c.voxel * c.voxel);
  EXPECT_GE(voxels, 10 - 1e-9);
  EXPECT_LE(voxels, 11 + 1e-9);
  EXPECT_NEAR(r.reachable.quarter, r.reachable.all, 1e-12);  // 5000 samples already fill 10 voxels
  // The envelope: the farthest point from the base axis (x = 0.003, y = 0.004) is about 0.1 m away.
  double far = 0;
  for (double e : r.envelope_r)
    if (std::isfinite(e)) far = std::max(far, e);
  EXPECT_NEAR(far, 0.1, 0.011);
  // No floor geom: --usable is refused, naming the geoms.
  c.usable = true;
  EXPECT_THROW(slide.map(c), InputError);
}

// The voxel is bounded by the arm's reach, and "converged" needs enough voxels: --voxel 10 made a
// grid of a few voxels that changed by nothing between 1/2 and all the samples.
TEST(Workspace, AVoxelAboveATenthOfTheReachIsRefusedAndFewVoxelsNeverConverge) {
  const SlideArm slide;
  for (const double v : {0.02, 0.0101, 10.0}) {
    try {
      slide.map(SlideArm::config(v));
      ADD_FAILURE() << v << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("more than a tenth of the arm's reach (0.1 m), too coarse to measure a volume; "
                                           "use at most 0.01 m"),
                std::string::npos)
          << e.what();
    }
  }
  // At a tenth of the reach: 10 or 11 voxels that stop changing early, yet too few to converge.
  const WorkspaceResult r = slide.map(SlideArm::config(0.01));
  EXPECT_GE(r.reachable.voxels, 10);
  EXPECT_LE(r.reachable.voxels, 11);
  EXPECT_EQ(r.reachable.change(), 0.0);
  EXPECT_FALSE(r.reachable.enough_voxels());
  EXPECT_FALSE(r.reachable.converged());

  // The SO-101: its reach bounds the voxel the same way, and a grid of thousands of voxels that
  // settles does converge.
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  WorkspaceConfig s;
  s.samples = 2000000;
  s.ik_targets = 0;
  s.voxel = 0.2;
  EXPECT_THROW(workspace_map(arm.chain, arm.arrays, s), InputError);
  s.voxel = 0.04;
  const WorkspaceResult so = workspace_map(arm.chain, arm.arrays, s);
  EXPECT_GT(so.reachable.voxels, kMinConvergedVoxels);
  EXPECT_NEAR(so.reachable.all, so.reachable.voxels * 0.064, 1e-9);  // litres of 4 cm voxels
  EXPECT_LE(std::abs(so.reachable.change()), kConvergedChange);
  EXPECT_TRUE(so.reachable.converged());
}

TEST(Workspace, BadConfigsThrowBeforeAllocating) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  WorkspaceConfig c;
  c.samples = 0;
  EXPECT_THROW(workspace_map(arm.chain, arm.arrays, c), InputError);
  c.samples = 100;
  c.voxel = 1e-5;  // 1e15 voxels
  try {
    workspace_map(arm.chain, arm.arrays, c);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("GB"), std::string::npos) << e.what();
  }
  EXPECT_GT(workspace_memory(arm.chain, 0.005, 2), 1e7);
}

// The progress: from the calling thread only, never decreasing, ending at the total.
TEST(Workspace, ProgressFromTheCallingThreadUpToTheTotal) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  WorkspaceConfig c = small(100000, 2);
  std::vector<int64_t> seen;
  bool other_thread = false;
  const std::thread::id caller = std::this_thread::get_id();
  c.progress = [&](int64_t done, int64_t total) {
    other_thread |= std::this_thread::get_id() != caller;
    EXPECT_EQ(total, 100000);
    seen.push_back(done);
  };
  workspace_map(arm.chain, arm.arrays, c);
  EXPECT_FALSE(other_thread);
  ASSERT_GE(seen.size(), 2u);
  for (size_t k = 1; k < seen.size(); ++k) EXPECT_GE(seen[k], seen[k - 1]);
  EXPECT_EQ(seen.back(), 100000);
}

// The map runs on the batch pool: a thread the system refuses is the pool's one-line error, and
// every thread that started is joined.
TEST(Workspace, AThreadThatDoesNotStartIsOneLineAndJoinsTheOthers) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  const int before = test::live_threads();
  ASSERT_GT(before, 0);
  detail::batch_before_thread_start = [](int worker) {
    if (worker == 2) throw std::system_error(EAGAIN, std::generic_category(), "pthread_create");
  };
  try {
    workspace_map(arm.chain, arm.arrays, small(20000, 4));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find("cannot set up a batch on 4 threads (thread 3 did not start: "), 0u) << what;
    EXPECT_NE(what.find("Resource temporarily unavailable); use fewer threads"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  detail::batch_before_thread_start = nullptr;
  EXPECT_EQ(test::live_threads_settled(before), before);
  EXPECT_GT(workspace_map(arm.chain, arm.arrays, small(20000, 4)).reachable.all, 0);  // and then it runs
}

}  // namespace
}  // namespace armkin::experiments
