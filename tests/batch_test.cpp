// The batch API against the single calls, on 1 and 2 threads: Jacobians and IK equal to the last
// bit; the FK (end frame, the across-poses kernel) equal to forward_kinematics_end_many's bits
// whatever the thread count, and within 5e-16 m (1e-15 per rotation entry) of the single calls.
#include "armkin/batch.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <climits>
#include <cstring>
#include <fstream>
#include <mutex>
#include <new>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "armkin/error.hpp"
#include "armkin/jacobian.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "core/batch_testing.hpp"
#include "mujoco_fixture.hpp"
#include "threads.hpp"

namespace armkin {
namespace {

// Bitwise equality of two double arrays (== would let -0 and +0, or two NaNs, pass or fail).
bool same_bits(const double* a, const double* b, size_t n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }

std::vector<double> random_poses(const Chain& chain, int count, uint64_t seed) {
  std::vector<double> q(static_cast<size_t>(count) * chain.dof());
  Rng rng(seed);
  for (int i = 0; i < count; ++i) sample_q(chain, rng, &q[static_cast<size_t>(i) * chain.dof()]);
  return q;
}

// Positions (per pose, the distance) within tol and rotation entries within rot_tol.
bool near_poses(const std::vector<double>& p, const std::vector<double>& p_ref, const std::vector<double>& R,
                const std::vector<double>& R_ref, double tol, double rot_tol) {
  for (size_t i = 0; i < p.size() / 3; ++i) {
    const double dx = p[3 * i] - p_ref[3 * i], dy = p[3 * i + 1] - p_ref[3 * i + 1], dz = p[3 * i + 2] - p_ref[3 * i + 2];
    if (!(std::sqrt(dx * dx + dy * dy + dz * dz) <= tol)) return false;
  }
  for (size_t k = 0; k < R.size(); ++k)
    if (!(std::fabs(R[k] - R_ref[k]) <= rot_tol)) return false;
  return true;
}

void expect_fk_and_jacobian_match(const Chain& chain, int count) {
  const size_t n = chain.dof();
  std::vector<double> q = random_poses(chain, count, 3);
  // A pose at qpos0 exercises the exact zero-angle shortcut.
  for (size_t c = 0; c < n; ++c) q[c] = chain.joints()[chain.coord_joint()[c]].qpos0;
  // Single-call references.
  FkWorkspace ws(chain);
  std::vector<double> p_ref(3 * count), R_ref(9 * count), jp_ref(3 * n * count), jr_ref(3 * n * count);
  for (int i = 0; i < count; ++i) {
    forward_kinematics(chain, &q[n * i], ws);
    std::copy(ws.p_WE.begin(), ws.p_WE.end(), &p_ref[3 * i]);
    std::copy(ws.R_WE.begin(), ws.R_WE.end(), &R_ref[9 * i]);
    jacobian(chain, ws, &jp_ref[3 * n * i], &jr_ref[3 * n * i]);
  }
  // The across-poses kernel in one call: what every thread count must give, bit for bit.
  std::vector<double> p_many(3 * count), R_many(9 * count);
  forward_kinematics_end_many(chain, q.data(), count, p_many.data(), R_many.data());
  EXPECT_TRUE(near_poses(p_many, p_ref, R_many, R_ref, 5e-16, 1e-15));
  for (int threads : {1, 2}) {
    BatchWorkspace batch(chain, threads);
    std::vector<double> p(3 * count), R(9 * count), jp(3 * n * count), jr(3 * n * count);
    batch_fk(chain, batch, q.data(), count, p.data(), R.data());
    EXPECT_TRUE(same_bits(p.data(), p_many.data(), p.size())) << threads << " threads";
    EXPECT_TRUE(same_bits(R.data(), R_many.data(), R.size())) << threads << " threads";
    // Positions only: the rotations are optional (their own across-poses bits, within the bound).
    std::vector<double> p2(3 * count), p2_many(3 * count);
    forward_kinematics_end_many(chain, q.data(), count, p2_many.data(), nullptr);
    batch_fk(chain, batch, q.data(), count, p2.data(), nullptr);
    EXPECT_TRUE(same_bits(p2.data(), p2_many.data(), p2.size())) << threads << " threads";
    EXPECT_TRUE(near_poses(p2, p_ref, {}, {}, 5e-16, 1e-15)) << threads << " threads";
    batch_jacobian(chain, batch, q.data(), count, jp.data(), jr.data());
    EXPECT_TRUE(same_bits(jp.data(), jp_ref.data(), jp.size())) << threads << " threads";
    EXPECT_TRUE(same_bits(jr.data(), jr_ref.data(), jr.size())) << threads << " threads";
  }
}

TEST(Batch, So101FkAndJacobianMatchSingleCalls) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  expect_fk_and_jacobian_match(arm.chain, 2000);
}

TEST(Batch, TrapChainsFkAndJacobianEqualSingleCalls) {
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    auto m = test::load_xml(test::trap_model_xml(seed, 3));
    const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), ChainSpec{"tip", "", {}});
    expect_fk_and_jacobian_match(chain, 300);
  }
}

TEST(Batch, EndFrameFkEqualsFullFk) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  FkWorkspace full(arm.chain), end(arm.chain);
  const std::vector<double> q = random_poses(arm.chain, 1000, 9);
  for (int i = 0; i < 1000; ++i) {
    forward_kinematics(arm.chain, &q[i * arm.chain.dof()], full);
    forward_kinematics_end(arm.chain, &q[i * arm.chain.dof()], end);
    ASSERT_TRUE(same_bits(full.p_WE.data(), end.p_WE.data(), 3));
    ASSERT_TRUE(same_bits(full.R_WE.data(), end.R_WE.data(), 9));
  }
}

void expect_ik_matches(const IkOptions& options, bool with_direction, bool seeded) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  const Chain& chain = arm.chain;
  const size_t n = chain.dof();
  constexpr int kCount = 24;
  // Reachable targets: the end frame of random poses.
  const std::vector<double> q_goal = random_poses(chain, kCount, 5);
  std::vector<IkTarget> targets(kCount);
  FkWorkspace ws(chain);
  for (int i = 0; i < kCount; ++i) {
    forward_kinematics(chain, &q_goal[n * i], ws);
    targets[i].p_WE = ws.p_WE;
    if (with_direction) {
      targets[i].has_direction = true;
      targets[i].axis = 2;
      targets[i].direction_W = {ws.R_WE[2], ws.R_WE[5], ws.R_WE[8]};
    }
  }
  // A zero seed from the caller (within the SO-101's limits), or the solver's own seeds.
  const std::vector<double> zeros(n * kCount, 0.0);
  const double* q_init = seeded ? zeros.data() : nullptr;
  IkWorkspace iws(chain);
  IkResult single;
  std::vector<double> q_ref(n * kCount), res_ref(kCount);
  std::vector<IkStatus> st_ref(kCount);
  std::vector<int> it_ref(kCount);
  for (int i = 0; i < kCount; ++i) {
    solve_ik(chain, targets[i], q_init ? q_init + n * i : nullptr, options, iws, single);
    std::copy(single.q.begin(), single.q.end(), &q_ref[n * i]);
    st_ref[i] = single.status;
    res_ref[i] = single.residual;
    it_ref[i] = single.iterations;
  }
  int solved = 0;
  for (IkStatus s : st_ref) solved += s == IkStatus::kSolved;
  EXPECT_GE(solved, kCount - 1) << "the references should be mostly solved";
  for (int threads : {1, 2}) {
    BatchWorkspace batch(chain, threads);
    std::vector<double> q(n * kCount), res(kCount);
    std::vector<IkStatus> st(kCount);
    std::vector<int> it(kCount);
    batch_ik(chain, batch, targets.data(), kCount, q_init, options, q.data(), st.data(),
             res.data(), it.data());
    EXPECT_TRUE(same_bits(q.data(), q_ref.data(), q.size())) << threads << " threads";
    EXPECT_TRUE(same_bits(res.data(), res_ref.data(), res.size())) << threads << " threads";
    EXPECT_EQ(st, st_ref) << threads << " threads";
    EXPECT_EQ(it, it_ref) << threads << " threads";
  }
}

TEST(Batch, IkDefaultEqualsSingleCalls) {
  IkOptions o = IkOptions::default_solver();
  o.tolerance = 1e-6;
  expect_ik_matches(o, false, true);
  expect_ik_matches(o, false, false);
}
TEST(Batch, IkDlsEqualsSingleCalls) { expect_ik_matches(IkOptions::dls(), false, true); }
TEST(Batch, IkDirectionTaskEqualsSingleCalls) { expect_ik_matches(IkOptions::default_solver(), true, false); }

TEST(Batch, RepeatedRunsAndEmptyBatches) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  BatchWorkspace batch(arm.chain, 2);
  const std::vector<double> q = random_poses(arm.chain, 64, 11);
  std::vector<double> a(3 * 64), b(3 * 64);
  batch_fk(arm.chain, batch, q.data(), 64, a.data(), nullptr);
  for (int k = 0; k < 50; ++k) batch_fk(arm.chain, batch, q.data(), 64, b.data(), nullptr);
  EXPECT_TRUE(same_bits(a.data(), b.data(), a.size()));
  batch_fk(arm.chain, batch, q.data(), 0, nullptr, nullptr);  // nothing to do, nothing touched
  batch_fk(arm.chain, batch, q.data(), 1, b.data(), nullptr);
  EXPECT_TRUE(same_bits(a.data(), b.data(), 3));
}

// run() as a pool for any job (the workspace map uses it): every item once, each slot's index
// its thread's (slot 0 the caller's), on pools with and without IK seed tables; each claim the
// size its schedule gives for where it starts.
struct PoolJob {
  std::vector<int>* item_slot;        // which slot ran each item
  std::vector<std::thread::id>* ids;  // the thread of each slot
  std::mutex* mutex;
  std::vector<std::pair<int, int>>* claims;  // [begin, end) of every call
};
void pool_job(const void* context, BatchWorkspace::Slot& slot, int begin, int end) {
  const PoolJob& c = *static_cast<const PoolJob*>(context);
  (*c.ids)[slot.index] = std::this_thread::get_id();
  for (int i = begin; i < end; ++i) (*c.item_slot)[i] += slot.index + 1;
  std::lock_guard<std::mutex> lock(*c.mutex);
  c.claims->emplace_back(begin, end);
}

TEST(Batch, RunIsAPoolOverItemsWithOneSlotPerThread) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  using Schedule = BatchWorkspace::Schedule;
  struct Case {
    int count, chunk;
    Schedule schedule;
  };
  // Counts below, at and past one chunk, and many chunks; the guided schedule's claims shrink to
  // the chunk, the fixed one's are the chunk (the last one what is left).
  const Case cases[] = {{10007, 3, Schedule::kFixed}, {10007, 3, Schedule::kGuided}, {1, 256, Schedule::kGuided},
                        {255, 256, Schedule::kGuided}, {257, 256, Schedule::kGuided}, {65536, 256, Schedule::kGuided},
                        {7, 1, Schedule::kFixed}};
  for (const int seed_samples : {kDefaultSeedTableSamples, 0}) {
    for (const int threads : {1, 2, 3}) {
      BatchWorkspace pool(arm.chain, threads, seed_samples);
      ASSERT_EQ(pool.threads(), threads);
      for (int t = 0; t < threads; ++t) EXPECT_EQ(pool.slot(t).index, t);
      for (const Case& k : cases) {
        SCOPED_TRACE(std::to_string(threads) + " threads, seed table " + std::to_string(seed_samples) + ", " +
                     std::to_string(k.count) + " items, chunk " + std::to_string(k.chunk) +
                     (k.schedule == Schedule::kGuided ? " guided" : " fixed"));
        const std::thread::id none{};
        std::vector<std::thread::id> ids(threads, none);
        std::vector<int> item_slot(k.count, 0);
        std::mutex mutex;
        std::vector<std::pair<int, int>> claims;
        const PoolJob job{&item_slot, &ids, &mutex, &claims};
        pool.run(pool_job, &job, k.count, k.chunk, k.schedule);
        for (size_t i = 0; i < item_slot.size(); ++i) {
          ASSERT_GE(item_slot[i], 1) << "item " << i << " not run";
          ASSERT_LE(item_slot[i], threads) << "item " << i << " run twice or by a slot out of range";
        }
        if (threads == 1) {  // no hand-over: one call over every item
          ASSERT_EQ(claims.size(), 1u);
          EXPECT_EQ(claims[0], std::make_pair(0, k.count));
        } else {
          for (const auto& [begin, end] : claims) {
            const int left = k.count - begin;
            const int size = k.schedule == Schedule::kGuided ? std::max(k.chunk, left / (2 * threads)) : k.chunk;
            EXPECT_EQ(end - begin, std::min(size, left)) << "claim at " << begin;
          }
          if (k.schedule == Schedule::kGuided && k.count == 65536) {
            EXPECT_LT(claims.size(), 40u);  // a few large claims, then chunks of 256 (not 256 chunks)
          }
        }
        // Slot 0 is the calling thread. With workers, it may find every chunk taken (a busy
        // machine): then it ran nothing, which is allowed; with 1 thread it ran everything.
        if (threads == 1 || ids[0] != none) {
          EXPECT_EQ(ids[0], std::this_thread::get_id());
        }
        for (int t = 1; t < threads; ++t) EXPECT_NE(ids[t], std::this_thread::get_id());
      }
    }
  }
  // A pool without seed tables still solves IK (no table seeds), as batch_ik on any pool does.
  BatchWorkspace bare(arm.chain, 2, 0);
  const std::vector<double> q = random_poses(arm.chain, 4, 11);
  std::vector<double> p(12);
  batch_fk(arm.chain, bare, q.data(), 4, p.data(), nullptr);
  std::vector<IkTarget> targets(4);
  for (int i = 0; i < 4; ++i) targets[i].p_WE = {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
  std::vector<double> q_out(4 * arm.chain.dof());
  std::vector<IkStatus> status(4);
  batch_ik(arm.chain, bare, targets.data(), 4, q.data(), IkOptions::default_solver(), q_out.data(), status.data(),
           nullptr, nullptr);
  for (IkStatus st : status) EXPECT_EQ(st, IkStatus::kSolved);  // seeded at the answers
}

TEST(Batch, BadThreadCountOrChainIsInputError) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  EXPECT_THROW(BatchWorkspace(arm.chain, 0), InputError);
  const mj::Arm sub = mj::load_arm(test::embedded_so101(), {"gripperframe", "", {"elbow_flex"}});
  BatchWorkspace batch(sub.chain, 1);
  std::vector<double> q(5), p(3);
  EXPECT_THROW(batch_fk(arm.chain, batch, q.data(), 1, p.data(), nullptr), InputError);
}

// One limit for every face: 1 to 64 threads. 10^6 used to grow past 4 GB and never return.
TEST(Batch, ThreadCountsOutsideOneTo64AreRefused) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  for (const int t : {0, -1, 65, 400, 1000000, INT_MIN, INT_MAX}) {
    SCOPED_TRACE(t);
    try {
      BatchWorkspace batch(arm.chain, t);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), ("thread count " + std::to_string(t) + " is not valid; use 1 to 64").c_str());
    }
  }
  EXPECT_THROW(check_thread_count(1LL << 40), InputError);
  EXPECT_NO_THROW(check_thread_count(1));
  EXPECT_NO_THROW(check_thread_count(kMaxBatchThreads));
  // The largest count works, and gives the one-thread bits.
  const std::vector<double> q = random_poses(arm.chain, 5000, 5);
  std::vector<double> a(3 * 5000), b(3 * 5000);
  BatchWorkspace one(arm.chain, 1), most(arm.chain, kMaxBatchThreads);
  batch_fk(arm.chain, one, q.data(), 5000, a.data(), nullptr);
  batch_fk(arm.chain, most, q.data(), 5000, b.data(), nullptr);
  EXPECT_TRUE(same_bits(a.data(), b.data(), a.size()));
}

// The hook fails worker `g_fail_at` (as std::thread does when the system refuses a thread, or
// with bad_alloc), and is removed again however the test ends.
int g_fail_at = 0;
bool g_bad_alloc = false;
struct FailingThreadStart {
  FailingThreadStart(int at, bool bad_alloc) {
    g_fail_at = at;
    g_bad_alloc = bad_alloc;
    detail::batch_before_thread_start = [](int worker) {
      if (worker != g_fail_at) return;
      if (g_bad_alloc) throw std::bad_alloc();
      throw std::system_error(EAGAIN, std::generic_category(), "pthread_create");
    };
  }
  ~FailingThreadStart() { detail::batch_before_thread_start = nullptr; }
};

// A thread that does not start: the started workers are stopped and joined (they used to be
// left waiting on a condition variable that was being destroyed: a hang), and the error says
// what happened and what to do.
TEST(Batch, AThreadThatDoesNotStartStopsTheOthersAndIsOneLine) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  const int before = test::live_threads();
  ASSERT_GT(before, 0);
  for (const int at : {1, 5, 7}) {
    for (const bool bad_alloc : {false, true}) {
      SCOPED_TRACE("worker " + std::to_string(at) + (bad_alloc ? ", bad_alloc" : ", EAGAIN"));
      const FailingThreadStart fail(at, bad_alloc);
      try {
        BatchWorkspace batch(arm.chain, 8);
        ADD_FAILURE() << "no error";
      } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("cannot set up a batch on 8 threads (thread " + std::to_string(at + 1) + " did not start: "),
                  std::string::npos) << what;
        EXPECT_NE(what.find(bad_alloc ? "std::bad_alloc" : "Resource temporarily unavailable"), std::string::npos) << what;
        EXPECT_NE(what.find("); use fewer threads"), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      }
      EXPECT_EQ(test::live_threads_settled(before), before);  // every started worker was joined
    }
  }
  // Without the hook the same workspace starts and works.
  BatchWorkspace batch(arm.chain, 8);
  const std::vector<double> q = random_poses(arm.chain, 5000, 7);
  std::vector<double> p(3 * 5000);
  batch_fk(arm.chain, batch, q.data(), 5000, p.data(), nullptr);
  EXPECT_EQ(test::live_threads_settled(before + 7), before + 7);
}

// The same, for real: an address-space limit too small for 64 thread stacks, in a child process
// (a hang there is a SIGALRM, not a stuck test). Sanitizers reserve terabytes of address space
// at start-up, so the limit cannot be set under them.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
TEST(Batch, AnAddressSpaceLimitIsAnErrorNotAHang) { GTEST_SKIP() << "an address-space limit under a sanitizer"; }
#else
long vm_size_bytes() {
  std::ifstream f("/proc/self/status");
  std::string key;
  long kb = -1;
  while (f >> key)
    if (key == "VmSize:") f >> kb;
  return kb * 1024;
}

TEST(Batch, AnAddressSpaceLimitIsAnErrorNotAHang) {
  const mj::Arm arm = mj::load_arm(test::embedded_so101(), {});
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    alarm(60);
    const rlim_t limit = static_cast<rlim_t>(vm_size_bytes()) + (rlim_t{48} << 20);  // 48 MB more
    const rlimit r{limit, limit};
    if (setrlimit(RLIMIT_AS, &r) != 0) _exit(3);
    try {
      BatchWorkspace batch(arm.chain, kMaxBatchThreads);
      _exit(4);  // the limit did not bite: the test says nothing
    } catch (const InputError& e) {
      _exit(std::string(e.what()).find("cannot set up a batch on 64 threads") == 0 ? 0 : 1);
    } catch (...) {
      _exit(2);
    }
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_FALSE(WIFSIGNALED(status)) << "the child died of signal " << WTERMSIG(status) << " (14: the hang)";
  if (WEXITSTATUS(status) == 4) GTEST_SKIP() << "64 threads fit in 48 MB more address space here";
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: another message, 2: another exception, 3: setrlimit failed";
}
#endif

}  // namespace
}  // namespace armkin
