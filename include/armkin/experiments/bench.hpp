// The speed comparison behind `armkin bench`: armkin's FK, Jacobian, IK and batch FK beside
// mj_kinematics (+ mj_comPos + mj_jacSite) and Orocos KDL, all measured in one process on the
// same random poses and targets.
//
// Its timing harness is deliberately simple, so that the command line needs no Google Benchmark
// (bench/armkin-bench has the Google Benchmark version): the calling thread's CPU time
// (CLOCK_THREAD_CPUTIME_ID) around a block of calls, after a warm-up of every case, the cases
// interleaved round by round, and the median over rounds of the mean time per call. IK is timed target by target with
// steady_clock (the median of a few repetitions of each), and its figure is the median over
// targets. Batch throughput is wall-clock time (the median over runs), so it suffers when other
// processes share the cores.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/experiments/run_info.hpp"

namespace armkin::experiments {

struct BenchConfig {
  std::string model;     // empty: the embedded SO-101
  ChainSpec chain;
  uint64_t seed = 1;     // draws the poses and the IK targets
  int poses = 1024;      // random poses cycled through by every per-call timing
  int repetitions = 31;  // timed rounds (a pass over the poses for every per-call figure); the
                         // median is reported
  double warmup_seconds = 0.2;  // CPU time spent running every case before the timed rounds
  int targets = 200;     // IK targets (end-frame positions of other random poses)
  int ik_repetitions = 3;         // timed solves of each target
  int batch_poses = 65536;        // poses per batch FK run
  // Timed batch runs of each kind, in turns; the median is reported. 65536 poses take about a
  // millisecond, so 101 runs span a few tenths of a second: a few runs slowed by the VM's other
  // tenants (the 2-thread ones most) no longer move the median, as they did with 11.
  int batch_repetitions = 101;
  // The workspace's overhead (#29): workspace_map on this many samples (no floor test, no
  // direction) against the bare batch FK of as many poses, both on 2 threads, medians of
  // workspace_repetitions runs each, interleaved.
  int64_t workspace_samples = 10000000;
  int workspace_repetitions = 5;
  // A tiny budget for tests: a few poses and targets, a handful of repetitions.
  static BenchConfig quick();
};

struct BenchResult {
  RunInfo run;  // model, end frame, joints, the random poses, seed
  std::string mujoco_version;
  int dof = 0;
  int repetitions = 0, targets = 0, batch_poses = 0;
  bool optimized = false;      // the library was built with NDEBUG (a Release build)
  bool kdl_available = false;  // KDL was measured; the kdl_* figures are NaN otherwise
  std::string kdl_note;        // why KDL was not measured ("" when it was)
  std::string fk_simd;         // the fast kernel's build this CPU runs: "avx2" or "baseline"
  std::string batch_fk_simd;   // the batch FK's (across poses): "avx512", "avx2" or "baseline"

  // armkin, per call
  double fk_ns = 0;             // forward_kinematics_end: the end frame only (fast kernel)
  double fk_all_frames_ns = 0;  // forward_kinematics: every chain frame, axis and anchor
  double fk_jacobian_ns = 0;    // forward_kinematics + jacobian (jacp and jacr)
  double fk_mujoco_kernel_ns = 0;  // forward_kinematics_end with FkKernel::kMujoco (bit-exact)
  double ik_us = 0;             // solve_ik, default solver, position to 1 um, zero seed
  double ik_dls_us = 0;         // solve_ik, IkOptions::dls() (0.1 mm), zero seed
  double ik_solved_fraction = 0, ik_dls_solved_fraction = 0;
  // MuJoCo, per call
  double mj_kinematics_ns = 0;  // copy qpos + mj_kinematics (every body, geom and site)
  double mj_jacobian_ns = 0;    // mj_kinematics + mj_comPos + mj_jacSite
  double rne_ns = 0;            // inverse_dynamics (armkin/dynamics.hpp) from q, qd, qdd
  double gravity_ns = 0;        // gravity_torques from q
  double mj_rne_ns = 0;         // qpos, qvel, qacc + mj_kinematics + mj_comPos + mj_comVel + mj_rne
  // KDL, per call
  double kdl_fk_ns = 0;         // ChainFkSolverPos_recursive::JntToCart to the end frame
  double kdl_jacobian_ns = 0;   // ChainJntToJacSolver::JntToJac
  double kdl_lma_us = 0;        // ChainIkSolverPos_LMA, position-only weights, zero seed
  double kdl_lma_solved_fraction = 0;  // within 1e-5 m (by armkin's FK) and within the limits
  // Batch FK throughput (end frame positions, forward_kinematics_end_many on every thread), poses
  // per second
  double batch_fk_poses_per_s_1 = 0, batch_fk_poses_per_s_2 = 0;
  // The 2-thread figure over the threads' computing time alone (each thread's poses over its
  // seconds in the kernel, added), without the hand-over and the wait for the last claim: what
  // two threads of this machine deliver running the kernel side by side.
  double batch_fk_compute_poses_per_s_2 = 0;
  // The AVX2 + FMA build of the batch on 1 thread (what a CPU without AVX-512F runs), when this
  // CPU has it; NaN when it has not.
  double batch_fk_avx2_poses_per_s_1 = 0;
  // The workspace's overhead, on 2 threads: wall seconds of workspace_map over workspace_samples
  // samples, and of batch_fk over as many poses (the batch_poses array, run again and again).
  int64_t workspace_samples = 0;
  double workspace_map_s = 0, workspace_bare_fk_s = 0;
  // The batch's figures for each SIMD build the batch FK runs on this CPU (#43), narrowest first,
  // measured in the same turns as the figures above: what a CPU with only that build would see.
  struct IsaFigures {
    std::string isa;                   // "baseline", "avx2" or "avx512f"
    double batch_fk_poses_per_s_1 = 0;  // forward_kinematics_end_many with this build, 1 thread
    // workspace_map with this build, and the bare batch FK of as many poses with it, 2 threads, s
    double workspace_map_s = 0, workspace_bare_fk_s = 0;
    // forward_kinematics + jacobian pose after pose with this build of the single-pose kernel, 1
    // thread (batch_jacobian's work), Jacobians/s; NaN for avx512f (the single-pose kernel has no
    // such build)
    double batch_jacobian_per_s_1 = 0;
  };
  std::vector<IsaFigures> by_isa;
  // Batch FK with the rotations too (what Python's arm.fk(Q) computes), 2 threads, poses/s: the
  // C++ side of bench/python_bench.py's python_batch_vs_cpp.
  double batch_fk_rotations_poses_per_s_2 = 0;

  // The ratios (how many times faster armkin is), from the figures above.
  double fk_vs_mj() const { return mj_kinematics_ns / fk_ns; }
  double fk_vs_kdl() const { return kdl_fk_ns / fk_ns; }
  double jacobian_vs_mj() const { return mj_jacobian_ns / fk_jacobian_ns; }
  double rne_vs_mj() const { return mj_rne_ns / rne_ns; }
  double jacobian_vs_kdl() const { return kdl_jacobian_ns / fk_jacobian_ns; }
  double ik_vs_kdl_lma() const { return kdl_lma_us / ik_us; }
  // The batch's ratios (#29), machine-independent: the batch's poses/s on 1 thread times the
  // single-pose time (its SIMD gain); 2 threads over 1; the workspace over the bare batch FK.
  double batch_simd_speedup() const { return batch_fk_poses_per_s_1 * fk_ns * 1e-9; }
  double batch_simd_speedup_avx2() const { return batch_fk_avx2_poses_per_s_1 * fk_ns * 1e-9; }
  double batch_thread_scaling() const { return batch_fk_poses_per_s_2 / batch_fk_poses_per_s_1; }
  // The same over the threads' computing time: the machine's own two-thread scaling of the
  // kernel, the ceiling of batch_thread_scaling (their quotient is the pool's share of the call).
  double batch_thread_scaling_compute() const { return batch_fk_compute_poses_per_s_2 / batch_fk_poses_per_s_1; }
  double workspace_overhead() const { return workspace_map_s / workspace_bare_fk_s; }
  // by_isa's ratios: the build's batch rate times the single-pose time of the default build, its
  // workspace over its bare batch FK, its Jacobians' rate times fk_jacobian_ns.
  double batch_simd_speedup(const IsaFigures& f) const { return f.batch_fk_poses_per_s_1 * fk_ns * 1e-9; }
  double workspace_overhead(const IsaFigures& f) const { return f.workspace_map_s / f.workspace_bare_fk_s; }
  double batch_jacobian_speedup(const IsaFigures& f) const { return f.batch_jacobian_per_s_1 * fk_jacobian_ns * 1e-9; }
};

// Throws InputError for a count below 1 or a bad chain.
BenchResult run_bench(const BenchConfig& config);

// bench's parameters (besides the chain), its config from their values (quick: BenchConfig::quick's
// budget, with any count given replacing the budget's), and one run as JSON: the CLI's --json
// without the Pinocchio peer's keys, which `armkin bench` adds from its own process.
nlohmann::json to_json(const BenchResult& r);  // src/experiments/bench/spec.cpp
template <class Config, class Result>
class Spec;  // armkin/experiments/framework/spec.hpp
const Spec<BenchConfig, BenchResult>& bench_spec();  // src/experiments/bench/spec.cpp

}  // namespace armkin::experiments
