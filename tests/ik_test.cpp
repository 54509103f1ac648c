// The IK solver: the lesson's dls preset against its table, the default solver's acceptance
// figures on the SO-101, on random trap chains and on arm6, direction tasks, infeasible tasks,
// invalid input and the acceptance callback.
#include "armkin/ik.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "armkin/error.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "armkin/stats.hpp"
#include "mujoco_fixture.hpp"

namespace armkin {
namespace {

// The full acceptance counts run in the Release pass; the sanitizer pass runs a tenth of them
// (the assertions are the same).
#ifdef NDEBUG
constexpr int kScale = 10;
#else
constexpr int kScale = 1;
#endif

enum class Task { kPosition, kDirection, kPose };

struct BatchStats {
  int targets = 0, solved = 0, outside_limits = 0, false_success = 0;
  int mujoco_checked = 0;  // solutions re-measured by mj_kinematics
  double median_iterations = 0, median_residual = 0, worst_residual = 0, worst_rad = 0;
  long long total_iterations = 0;  // every attempt's iterations over every target, solved or not
  long long total_restarts = 0;
};

// The chain to site as the experiments load it; load() keeps the model beside it, for the tests
// that re-measure solutions with MuJoCo's FK.
mj::Arm load(const std::string& path, const std::string& site) { return mj::load_arm(path, {site, "", {}}); }
Chain load_chain(const std::string& path, const std::string& site) { return load(path, site).chain; }

// With m, every solution reported solved is re-measured by mj_kinematics as well: a solution
// only armkin's own FK believes in counts as a false success.
BatchStats run_batch(const Chain& chain, Task task, int n, const IkOptions& o, uint64_t seed,
                     const mjModel_* m = nullptr) {
  mj::DataPtr d;
  if (m) d = mj::make_data(m);
  mj::ReferencePose ref;
  Rng rng(seed);
  IkWorkspace ws(chain);
  IkResult r;
  FkWorkspace check(chain);
  std::vector<double> q(chain.dof());
  std::vector<double> its, res;
  BatchStats s;
  s.targets = n;
  for (int k = 0; k < n; ++k) {
    sample_q(chain, rng, q.data());
    forward_kinematics(chain, q.data(), check);
    IkTarget t;
    t.p_WE = check.p_WE;
    if (task == Task::kDirection) {
      t.has_direction = true;
      t.axis = k % 3;
      t.direction_W = {check.R_WE[t.axis], check.R_WE[3 + t.axis], check.R_WE[6 + t.axis]};
    } else if (task == Task::kPose) {
      t.has_rotation = true;
      t.R_WE = check.R_WE;
    }
    solve_ik(chain, t, nullptr, o, ws, r);
    s.total_iterations += r.iterations;
    s.total_restarts += r.restarts;
    for (int c = 0; c < chain.dof(); ++c) {
      const Range lim = limit_range(chain, c);
      s.outside_limits += r.q[c] < lim.lower || r.q[c] > lim.upper;
    }
    if (r.status != IkStatus::kSolved) continue;
    // Re-measure with a fresh FK: success must be real, not the solver's word.
    forward_kinematics(chain, r.q.data(), check);
    const double gap = norm(sub(check.p_WE, t.p_WE));
    s.false_success += gap > o.tolerance || gap != r.residual;
    if (m) {  // MuJoCo's FK agrees with armkin's to about 3e-16 m, far inside the margin
      mj::reference(m, d.get(), chain, r.q.data(), false, ref);
      s.false_success += norm(sub(ref.p_WE, t.p_WE)) > o.tolerance + 1e-13;
      ++s.mujoco_checked;
    }
    ++s.solved;
    its.push_back(r.iterations);
    res.push_back(r.residual);
    s.worst_residual = std::max(s.worst_residual, r.residual);
    s.worst_rad = std::max(s.worst_rad, r.residual_rad);
  }
  s.median_iterations = median(its);
  s.median_residual = median(res);
  return s;
}

// A batch solved to a nanometre (and, with angle, a nanoradian): at least `share` of its targets,
// none outside the limits, no success claimed beyond the tolerance.
void expect_solved(const BatchStats& s, double share, bool angle) {
  EXPECT_GE(s.solved, share * s.targets);
  EXPECT_LE(s.worst_residual, 1e-9);
  if (angle) {
    EXPECT_LE(s.worst_rad, 1e-9);
  }
  EXPECT_EQ(s.outside_limits, 0);
  EXPECT_EQ(s.false_success, 0);
}

void print(const char* what, const BatchStats& s) {
  std::printf("%-28s %6d/%-6d median it %4.1f median res %.3g worst res %.3g worst rad %.3g\n",
              what, s.solved, s.targets, s.median_iterations, s.median_residual,
              s.worst_residual, s.worst_rad);
}

TEST(Ik, DlsReproducesTheLessonsTable) {
  const mj::Arm so101 = load(test::embedded_so101(), "gripperframe");
  const BatchStats s = run_batch(so101.chain, Task::kPosition, 200, IkOptions::dls(), 1, so101.model.get());
  EXPECT_EQ(s.mujoco_checked, s.solved);
  print("dls, SO-101", s);
  EXPECT_GE(s.solved, 195);  // the lesson: 198 of 200
  EXPECT_LE(s.worst_residual, 1e-4);
  EXPECT_GE(s.median_iterations, 10);  // the lesson: 16; a fixed damping converges linearly
  EXPECT_LE(s.median_iterations, 25);
  EXPECT_EQ(s.outside_limits, 0);
  EXPECT_EQ(s.false_success, 0);
}

TEST(Ik, DefaultSolvesEverySo101TargetToANanometre) {
  const mj::Arm so101 = load(test::embedded_so101(), "gripperframe");
  const int n = 1000 * kScale;  // 10,000 in the Release pass
  const BatchStats s = run_batch(so101.chain, Task::kPosition, n, IkOptions{}, 7, so101.model.get());
  EXPECT_EQ(s.mujoco_checked, n);
  print("default, SO-101", s);
  EXPECT_EQ(s.solved, n);
  EXPECT_LE(s.worst_residual, 1e-9);
  EXPECT_LE(s.median_iterations, 8);
  EXPECT_EQ(s.outside_limits, 0);
  EXPECT_EQ(s.false_success, 0);
}

TEST(Ik, DefaultBeatsDlsOnTheSameTargets) {
  const Chain chain = load_chain(test::embedded_so101(), "gripperframe");
  const BatchStats d = run_batch(chain, Task::kPosition, 200, IkOptions::dls(), 1);
  const BatchStats s = run_batch(chain, Task::kPosition, 200, IkOptions{}, 1);
  EXPECT_EQ(s.solved, s.targets);
  EXPECT_GE(s.solved, d.solved);
  EXPECT_LT(s.median_iterations, d.median_iterations);
  EXPECT_LT(s.median_residual, d.median_residual * 1e-3);
}

// The work behind the default's speed, counted instead of timed (the times themselves are the
// bench's: `armkin bench` ik_us against ik_dls_us, BM_ArmkinIkDls): over the same 200 targets,
// every attempt's iterations (one FK and one Jacobian each) summed, failures and restarts
// included. The seed table puts the default's first attempt near the answer and its steps
// converge quadratically; dls's fixed damping converges linearly from one seed. Measured on
// MuJoCo 4.2.0's SO-101: 1002 iterations (11 restarts) against 10872 (103); the bound is 5x.
TEST(Ik, DefaultDoesAFifthOfDlssWorkOrLess) {
  const Chain chain = load_chain(test::embedded_so101(), "gripperframe");
  const BatchStats d = run_batch(chain, Task::kPosition, 200, IkOptions::dls(), 1);
  const BatchStats s = run_batch(chain, Task::kPosition, 200, IkOptions{}, 1);
  std::printf("200 targets: default %lld iterations (%lld restarts), dls %lld iterations (%lld restarts)\n",
              s.total_iterations, s.total_restarts, d.total_iterations, d.total_restarts);
  EXPECT_EQ(s.solved, s.targets);
  EXPECT_GT(s.total_iterations, 0);
  EXPECT_LT(5 * s.total_iterations, d.total_iterations);
  // The same targets, the same counts: deterministic, unlike a wall-clock race.
  const BatchStats again = run_batch(chain, Task::kPosition, 200, IkOptions{}, 1);
  EXPECT_EQ(again.total_iterations, s.total_iterations);
}

TEST(Ik, DefaultOnTrapChains) {
  const uint64_t chains = kScale == 1 ? 6 : 12;  // each chain builds two seed tables
  for (uint64_t seed = 1; seed <= chains; ++seed) {
    SCOPED_TRACE("trap chain seed " + std::to_string(seed));
    auto m = test::load_xml(test::trap_model_xml(seed, 3));
    ChainSpec spec;
    spec.site = "tip";
    const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), spec);
    ASSERT_GE(chain.dof(), 3);
    const int n = 100 * kScale;
    for (Task task : {Task::kPosition, Task::kPose}) {
      const BatchStats s = run_batch(chain, task, n, IkOptions{}, seed, m.get());
      EXPECT_EQ(s.mujoco_checked, s.solved);
      print(task == Task::kPose ? "trap chain, pose" : "trap chain, position", s);
      SCOPED_TRACE("dof " + std::to_string(chain.dof()));
      expect_solved(s, 0.999, false);
    }
  }
}

TEST(Ik, DefaultOnArm6PositionAndPose) {
  const mj::Arm arm6 = load(test::arm6(), "tool");
  const Chain& chain = arm6.chain;
  ASSERT_EQ(chain.dof(), 6);
  const int n = 200 * kScale;
  for (Task task : {Task::kPosition, Task::kPose}) {
    const BatchStats s = run_batch(chain, task, n, IkOptions{}, 3, arm6.model.get());
    print(task == Task::kPose ? "arm6, pose" : "arm6, position", s);
    expect_solved(s, 0.999, true);
  }
}

TEST(Ik, DirectionTargetsFromFk) {
  const Chain chain = load_chain(test::embedded_so101(), "gripperframe");
  const int n = 100 * kScale;
  const BatchStats s = run_batch(chain, Task::kDirection, n, IkOptions{}, 5);
  print("default, SO-101, direction", s);
  expect_solved(s, 0.99, true);
}

TEST(Ik, InfeasibleDirectionIsUnreachableWithTheClosestSolution) {
  const Chain chain = load_chain(test::embedded_so101(), "gripperframe");
  IkWorkspace ws(chain);
  IkResult r;
  // A point in front of the arm, with the gripper's x axis asked to point straight down and
  // then straight up: the second cannot be done at this point on a 5-joint arm.
  std::vector<double> q(chain.dof(), 0.0);
  forward_kinematics(chain, q.data(), ws.fk);
  IkTarget t;
  t.p_WE = ws.fk.p_WE;
  t.has_direction = true;
  t.axis = 2;
  t.direction_W = {ws.fk.R_WE[2], ws.fk.R_WE[5], ws.fk.R_WE[8]};
  IkOptions o;
  o.max_restarts = 10;
  solve_ik(chain, t, nullptr, o, ws, r);
  EXPECT_EQ(r.status, IkStatus::kSolved);
  // The gripper's z axis pointing along the line from the base: a rotation the wrist cannot
  // make while the tip stays at this point.
  const Vec3 zc{ws.fk.R_WE[2], ws.fk.R_WE[5], ws.fk.R_WE[8]};
  t.direction_W = {-zc[0], -zc[1], -zc[2]};
  solve_ik(chain, t, nullptr, o, ws, r);
  std::printf("infeasible direction: %s, residual %.3g m, %.3g rad, %d iterations\n",
              to_string(r.status), r.residual, r.residual_rad, r.iterations);
  EXPECT_EQ(r.status, IkStatus::kUnreachable);
  EXPECT_GT(r.residual_rad + r.residual / o.rotation_weight, 1e-3);
  for (int c = 0; c < chain.dof(); ++c) {
    const Range lim = limit_range(chain, c);
    EXPECT_GE(r.q[c], lim.lower);
    EXPECT_LE(r.q[c], lim.upper);
  }
  // The closest solution returned is no worse than the start.
  double p0, r0, p1, r1;
  ik_residual(chain, t, q.data(), ws, &p0, &r0);
  ik_residual(chain, t, r.q.data(), ws, &p1, &r1);
  EXPECT_LT(p1 * p1 + std::pow(o.rotation_weight * r1, 2), p0 * p0 + std::pow(o.rotation_weight * r0, 2));
}

TEST(Ik, OutOfReachIsUnreachableNeverSolved) {
  const Chain chain = load_chain(test::embedded_so101(), "gripperframe");
  IkWorkspace ws(chain);
  IkResult r;
  IkTarget t;
  t.p_WE = {2.0, 0.0, 0.3};  // two metres away; the arm reaches about half a metre
  IkOptions o;
  o.max_restarts = 5;
  solve_ik(chain, t, nullptr, o, ws, r);
  EXPECT_EQ(r.status, IkStatus::kUnreachable);
  EXPECT_GT(r.residual, 1.0);
  IkOptions d = IkOptions::dls();
  d.max_restarts = 2;
  solve_ik(chain, t, nullptr, d, ws, r);
  EXPECT_NE(r.status, IkStatus::kSolved);
}

TEST(Ik, InvalidInput) {
  const Chain chain = load_chain(test::embedded_so101(), "gripperframe");
  IkWorkspace ws(chain);
  IkResult r;
  IkOptions o;
  IkTarget t;
  t.p_WE = {std::numeric_limits<double>::quiet_NaN(), 0, 0.1};
  solve_ik(chain, t, nullptr, o, ws, r);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  t.p_WE = {0.2, 0, 0.1};
  t.has_direction = true;
  t.direction_W = {0, 0, 0};
  solve_ik(chain, t, nullptr, o, ws, r);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  t.direction_W = {0, 0, 1};
  t.axis = 3;
  solve_ik(chain, t, nullptr, o, ws, r);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  t.has_direction = false;
  std::vector<double> q(chain.dof(), 0.0);
  q[1] = 10.0;  // outside shoulder_lift's range
  solve_ik(chain, t, q.data(), o, ws, r);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
  for (int c = 0; c < chain.dof(); ++c) {
    const Range lim = limit_range(chain, c);
    EXPECT_GE(r.q[c], lim.lower);
    EXPECT_LE(r.q[c], lim.upper);
  }
  EXPECT_THROW(parse_ik_method("newton"), InputError);
  try {
    parse_ik_method("newton");
  } catch (const InputError& e) {  // no command-line option in a library message
    EXPECT_STREQ(e.what(), "unknown IK method 'newton'; methods: default, dls");
  }
  EXPECT_EQ(parse_ik_method("dls"), IkMethod::kDls);
}

TEST(Ik, FromSeedIsUsedAndDeterministic) {
  const Chain chain = load_chain(test::embedded_so101(), "gripperframe");
  IkWorkspace ws(chain);
  std::vector<double> q{0.3, -0.4, 0.5, 0.2, 0.1};
  forward_kinematics(chain, q.data(), ws.fk);
  IkTarget t;
  t.p_WE = ws.fk.p_WE;
  IkResult a, b;
  // Starting at a solution: nothing to do.
  solve_ik(chain, t, q.data(), IkOptions{}, ws, a);
  EXPECT_EQ(a.status, IkStatus::kSolved);
  EXPECT_EQ(a.iterations, 0);
  EXPECT_EQ(a.q, q);
  // The same call twice gives the same bits.
  t.p_WE[0] += 0.02;
  solve_ik(chain, t, nullptr, IkOptions{}, ws, a);
  solve_ik(chain, t, nullptr, IkOptions{}, ws, b);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.iterations, b.iterations);
}

// The acceptance callback: reject every solution with a negative first joint; the solver must
// restart until it finds one it may return, and say so when it cannot.
bool positive_pan(const double* q, void* user) {
  ++*static_cast<int*>(user);
  return q[0] > 0;
}

TEST(Ik, AcceptanceCallbackRejectsAndRestarts) {
  const Chain chain = load_chain(test::embedded_so101(), "gripperframe");
  IkWorkspace ws(chain);
  std::vector<double> q{0.8, 0.2, 0.3, 0.2, 0.1};
  forward_kinematics(chain, q.data(), ws.fk);
  IkTarget t;
  t.p_WE = ws.fk.p_WE;
  int calls = 0;
  IkOptions o;
  o.accept = positive_pan;
  o.accept_user = &calls;
  IkResult r;
  solve_ik(chain, t, nullptr, o, ws, r);
  EXPECT_EQ(r.status, IkStatus::kSolved);
  EXPECT_GT(r.q[0], 0);
  EXPECT_EQ(calls, r.rejected + 1);
  // Nothing is acceptable: not solved, and every rejection counted.
  o.accept = [](const double*, void*) { return false; };
  o.max_restarts = 4;
  solve_ik(chain, t, nullptr, o, ws, r);
  EXPECT_EQ(r.status, IkStatus::kUnreachable);
  EXPECT_EQ(r.rejected, 5);
}

}  // namespace
}  // namespace armkin

namespace armkin {
namespace {

// A workspace made for another chain, even one of the same size, is refused with its own status
// and NaN outputs, never an out-of-bounds read or an answer for the wrong limits.
TEST(Ik, WrongWorkspaceIsRefused) {
  const auto [full, shorter] = test::so101_full_and_shorter();
  const Chain swapped = swap_link_offsets(full, 1, 2);  // same sizes, other numbers
  IkTarget t;
  t.p_WE = {0.2, 0, 0.15};
  IkResult r;
  for (const Chain* other : {&shorter, &swapped}) {
    IkWorkspace ws(*other, 256);
    EXPECT_FALSE(ws.fits(full));
    solve_ik(full, t, nullptr, IkOptions{}, ws, r);
    EXPECT_EQ(r.status, IkStatus::kWrongWorkspace);
    EXPECT_STREQ(to_string(r.status), "wrong_workspace");
    ASSERT_EQ(r.q.size(), static_cast<size_t>(full.dof()));
    for (double v : r.q) EXPECT_TRUE(std::isnan(v));
    EXPECT_TRUE(std::isnan(r.residual));
    double pos = 0, rad = 0;
    if (other == &shorter) {
      ik_residual(full, t, r.q.data(), ws, &pos, &rad);
      EXPECT_TRUE(std::isnan(pos));
    }
  }
  IkWorkspace ws(full, 256);
  EXPECT_TRUE(ws.fits(full));
  solve_ik(full, t, nullptr, IkOptions{}, ws, r);
  EXPECT_NE(r.status, IkStatus::kWrongWorkspace);
}

// A direction of any finite magnitude is the same task as its unit vector.
TEST(Ik, HugeAndTinyDirectionsAreNormalisedWithoutOverflow) {
  auto m = mj::load_model(test::embedded_so101());
  const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), {});
  IkWorkspace ws(chain, 1024);
  IkTarget t;
  t.p_WE = {0.2, 0, 0.15};
  t.has_direction = true;
  IkResult unit, huge, tiny;
  t.direction_W = {1, 1, 0};
  solve_ik(chain, t, nullptr, IkOptions{}, ws, unit);
  t.direction_W = {1e300, 1e300, 0};
  solve_ik(chain, t, nullptr, IkOptions{}, ws, huge);
  t.direction_W = {1e-300, 1e-300, 0};
  solve_ik(chain, t, nullptr, IkOptions{}, ws, tiny);
  EXPECT_NE(huge.status, IkStatus::kInvalidInput);
  EXPECT_EQ(huge.status, unit.status);
  EXPECT_EQ(huge.q, unit.q);
  EXPECT_EQ(tiny.q, unit.q);
  EXPECT_EQ(huge.residual_rad, unit.residual_rad);
}


// Issue 27: a rotation target must be a rotation (orthonormal, determinant +1, within 1e-6).
TEST(Ik, RotationTargetMustBeARotation) {
  const Mat3 I{1, 0, 0, 0, 1, 0, 0, 0, 1};
  EXPECT_EQ(rotation_target_problem(I), "");
  const double c = std::cos(0.3), s = std::sin(0.3);
  EXPECT_EQ(rotation_target_problem(Mat3{c, -s, 0, s, c, 0, 0, 0, 1}), "");
  EXPECT_EQ(rotation_target_problem(Mat3{0, 0, 1, 1, 0, 0, 0, 1, 0}), "");  // a cyclic permutation: det +1
  // float32 rounding (about 6e-8 per entry) passes.
  EXPECT_EQ(rotation_target_problem(Mat3{static_cast<float>(c), static_cast<float>(-s), 0, static_cast<float>(s),
                                         static_cast<float>(c), 0, 0, 0, 1}), "");
  for (const Mat3& R : {Mat3{1, 0, 0, 0, 1, 0, 0, 0, -1}, Mat3{0, 1, 0, 1, 0, 0, 0, 0, 1}, Mat3{-1, 0, 0, 0, -1, 0, 0, 0, -1}})
    EXPECT_NE(rotation_target_problem(R).find("determinant is -1, not +1"), std::string::npos);
  for (const Mat3& R : {Mat3{2, 0, 0, 0, 2, 0, 0, 0, 2}, Mat3{}, Mat3{1, 1e-5, 0, 0, 1, 0, 0, 0, 1}})
    EXPECT_NE(rotation_target_problem(R).find("not orthonormal"), std::string::npos);
  EXPECT_NE(rotation_target_problem(Mat3{NAN, 0, 0, 0, 1, 0, 0, 0, 1}).find("not finite"), std::string::npos);
  // solve_ik refuses such a target, whatever the chain.
  const Chain chain = mj::load_arm(test::embedded_so101(), ChainSpec{}).chain;
  IkWorkspace ws(chain);
  IkTarget t;
  t.p_WE = {0.2, 0, 0.1};
  t.has_rotation = true;
  t.R_WE = Mat3{1, 0, 0, 0, 1, 0, 0, 0, -1};
  IkResult r;
  solve_ik(chain, t, nullptr, IkOptions{}, ws, r);
  EXPECT_EQ(r.status, IkStatus::kInvalidInput);
}

}  // namespace
}  // namespace armkin
