// The no-allocation guarantee: after warm-up, FK, the Jacobian, inverse dynamics, IK (sized out.q;
// both methods; position and direction tasks) and batch runs make no heap allocation at all.
//
// This test binary replaces the global operator new / delete with counting versions over
// malloc / free. Under AddressSanitizer the executable's replacement still takes precedence
// over the runtime's (and ASan keeps checking through malloc), so the count stays valid there.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "armkin/batch.hpp"
#include "armkin/dynamics.hpp"
#include "armkin/fk.hpp"
#include "armkin/ik.hpp"
#include "armkin/jacobian.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "mujoco_fixture.hpp"

namespace {
std::atomic<long> g_allocations{0};

void* counted_alloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* counted_alloc_aligned(std::size_t size, std::align_val_t align) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(align);
  // aligned_alloc wants a multiple of the alignment.
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return counted_alloc(size); }
void* operator new[](std::size_t size) { return counted_alloc(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size ? size : 1);
}
void* operator new(std::size_t size, std::align_val_t a) { return counted_alloc_aligned(size, a); }
void* operator new[](std::size_t size, std::align_val_t a) { return counted_alloc_aligned(size, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace armkin {
namespace {

// Allocations made while running f.
template <class F>
long allocations_in(F&& f) {
  const long before = g_allocations.load();
  f();
  return g_allocations.load() - before;
}

struct Inputs {
  mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  const Chain& chain = arm.chain;
  int n = chain.dof();
  std::vector<double> q;  // (kPoses x dof)
  std::vector<IkTarget> position, direction;
  static constexpr int kPoses = 64;

  Inputs() {
    q.resize(kPoses * n);
    Rng rng(2);
    for (int i = 0; i < kPoses; ++i) sample_q(chain, rng, &q[i * n]);
    FkWorkspace ws(chain);
    std::vector<double> qt(n);
    for (int i = 0; i < 8; ++i) {
      sample_q(chain, rng, qt.data());
      forward_kinematics(chain, qt.data(), ws);
      IkTarget t;
      t.p_WE = ws.p_WE;
      position.push_back(t);
      t.has_direction = true;
      t.direction_W = {ws.R_WE[2], ws.R_WE[5], ws.R_WE[8]};
      direction.push_back(t);
    }
  }
};

TEST(NoAllocation, CountingAllocatorSeesAllocations) {
  // The counter works: a vector of doubles is one allocation.
  static double* volatile sink = nullptr;  // keeps the allocation from being optimised away
  const long count = allocations_in([] {
    std::vector<double> v(10);
    sink = v.data();
  });
  EXPECT_EQ(count, 1);
  EXPECT_NE(sink, nullptr);
}

TEST(NoAllocation, FkAndJacobian) {
  Inputs s;
  FkWorkspace ws(s.chain);
  std::vector<double> jacp(3 * s.n), jacr(3 * s.n);
  auto run = [&] {
    for (int i = 0; i < Inputs::kPoses; ++i) {
      forward_kinematics(s.chain, &s.q[i * s.n], ws);
      jacobian(s.chain, ws, jacp.data(), jacr.data());
      forward_kinematics_end(s.chain, &s.q[i * s.n], ws);
    }
  };
  run();  // warm-up
  EXPECT_EQ(allocations_in(run), 0);
}

void expect_ik_allocates_nothing(const IkOptions& options, const std::vector<IkTarget>& targets,
                                 const Inputs& s) {
  IkWorkspace ws(s.chain);
  IkResult out;
  out.q.resize(s.n);
  int solved = 0;
  auto run = [&] {
    solved = 0;
    for (const IkTarget& t : targets) {
      solve_ik(s.chain, t, nullptr, options, ws, out);
      solved += out.status == IkStatus::kSolved;
    }
  };
  run();
  EXPECT_EQ(allocations_in(run), 0) << to_string(options.method);
  // The calls did real work (solve rates themselves are ik_test's business).
  EXPECT_GE(2 * solved, static_cast<int>(targets.size())) << to_string(options.method);
}

TEST(NoAllocation, InverseDynamics) {
  const Inputs in;
  DynamicsWorkspace ws(in.chain);
  std::vector<double> qd(in.n, 0.5), qdd(in.n, -2.0), tau(in.n);
  gravity_torques(in.chain, ws, in.q.data(), tau.data());  // warm-up
  EXPECT_EQ(allocations_in([&] {
              for (int i = 0; i < Inputs::kPoses; ++i) {
                gravity_torques(in.chain, ws, &in.q[i * in.n], tau.data());
                inverse_dynamics(in.chain, ws, &in.q[i * in.n], qd.data(), qdd.data(), tau.data());
                armature_torques(in.chain, qdd.data(), tau.data());
              }
            }),
            0);
}

TEST(NoAllocation, IkBothMethodsPositionAndDirection) {
  Inputs s;
  IkOptions fine = IkOptions::default_solver();
  fine.tolerance = 1e-6;
  expect_ik_allocates_nothing(fine, s.position, s);
  expect_ik_allocates_nothing(IkOptions::default_solver(), s.direction, s);
  expect_ik_allocates_nothing(IkOptions::dls(), s.position, s);
  expect_ik_allocates_nothing(IkOptions::dls(), s.direction, s);
}

TEST(NoAllocation, BatchRunsOnTwoThreads) {
  Inputs s;
  BatchWorkspace batch(s.chain, 2);
  std::vector<double> p(3 * Inputs::kPoses), R(9 * Inputs::kPoses);
  std::vector<double> jacp(3 * s.n * Inputs::kPoses), jacr(3 * s.n * Inputs::kPoses);
  const int nt = static_cast<int>(s.position.size());
  std::vector<double> q_ik(s.n * nt);
  std::vector<IkStatus> status(nt);
  const IkOptions options = IkOptions::default_solver();
  auto run = [&] {
    batch_fk(s.chain, batch, s.q.data(), Inputs::kPoses, p.data(), R.data());
    batch_jacobian(s.chain, batch, s.q.data(), Inputs::kPoses, jacp.data(), jacr.data());
    batch_ik(s.chain, batch, s.position.data(), nt, nullptr, options, q_ik.data(), status.data(),
             nullptr, nullptr);
  };
  run();
  EXPECT_EQ(allocations_in(run), 0);
}

}  // namespace
}  // namespace armkin
