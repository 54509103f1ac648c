// armkin-pinocchio-bench: armkin beside Pinocchio (C++, the pin wheel's) in one run, on the same
// arm, poses and IK targets; prints one JSON object. Never installed; not the CLI (issue 28).
//
//   build/bin/armkin-pinocchio-bench [MODEL] [--quick]    (MODEL: default the embedded SO-101)
//
// Pinocchio's model is built from armkin's chain (pinocchio_peer.cpp) and checked first: its end
// frame must match armkin's FK within 1e-14 m over the 1000 poses, else exit 1 with no timing.
// FK: forwardKinematics + updateFramePlacement against forward_kinematics_end; Jacobian:
// computeFrameJacobian (LOCAL_WORLD_ALIGNED) against forward_kinematics + jacobian; IK: CLIK
// (damped least squares, integrate, clipped) against solve_ik's default solver, both from the
// zero pose, on the same 200 targets, to 1 um. Inverse dynamics: rnea against inverse_dynamics
// (random velocities in [-3, 3] rad/s and accelerations in [-10, 10] rad/s^2), and
// computeGeneralizedGravity against gravity_torques, after the torques agree within 1e-9 relative
// over the poses (else exit 1). Each pair is timed in rounds, in turns (in_turns below): the times
// are the medians over rounds, and each ratio the median of the rounds' ratios.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "armkin/dynamics.hpp"
#include "armkin/fk.hpp"
#include "armkin/ik.hpp"
#include "armkin/jacobian.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "pinocchio_peer.hpp"

using namespace armkin;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// armkin's and Pinocchio's call timed in rounds, in turns (issue 43): each round is one pass of
// `calls` calls of each, back to back (a fraction of a second apart: the VM changes speed within
// seconds), the order swapped every round; each figure is the median over rounds of the mean
// time per call, and the ratio the median of the rounds' ratios (Pinocchio's time over armkin's),
// as the MuJoCo and KDL ratios of `armkin bench` are. One untimed pass of each first.
struct InTurns {
  double armkin_ns, pin_ns, ratio;
};
template <class A, class P>
InTurns in_turns(int calls, int rounds, A&& armkin, P&& pin) {
  const auto pass = [calls](auto& f) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) f(i);
    return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / calls;
  };
  pass(armkin);
  pass(pin);
  std::vector<double> a(rounds), p(rounds), ratio(rounds);
  for (int r = 0; r < rounds; ++r) {
    if (r % 2 == 0) {
      a[r] = pass(armkin);
      p[r] = pass(pin);
    } else {
      p[r] = pass(pin);
      a[r] = pass(armkin);
    }
    ratio[r] = p[r] / a[r];
  }
  return {median(a), median(p), median(ratio)};
}

volatile double g_sink = 0;

}  // namespace

int main(int argc, char** argv) {
  std::string model;
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    else model = argv[i];
  }
  // Rounds: a pass over the poses is about 0.1 ms a side, over the IK targets a few ms for armkin
  // and a few hundred for Pinocchio.
  const int kPoses = 1000, kTargets = quick ? 20 : 200, kRounds = quick ? 5 : 41, kIkRounds = quick ? 3 : 7;
  constexpr double kTol = 1e-6;
  constexpr int kPinIterations = 1000;
  try {
    ChainSpec spec;
    if (!model.empty() && model.size() > 5 && model.substr(model.size() - 5) == ".urdf") spec.body = "gripper_frame_link";
    const mj::Arm arm = mj::load_arm(model, spec);
    const Chain& chain = arm.chain;
    const int n = chain.dof();
    Rng rng(1);
    std::vector<double> q(kPoses * n);
    for (int i = 0; i < kPoses; ++i) sample_q(chain, rng, &q[i * n]);
    FkWorkspace ws(chain);
    std::vector<IkTarget> targets(kTargets);
    std::vector<double> qt(n);
    for (auto& t : targets) {
      sample_q(chain, rng, qt.data());
      forward_kinematics(chain, qt.data(), ws);
      t.p_WE = ws.p_WE;
    }

    peer::PinocchioArm pin(chain);
    double p[3], R[9], worst = 0;
    for (int i = 0; i < kPoses; ++i) {
      forward_kinematics_end(chain, &q[i * n], ws);
      pin.fk(&q[i * n], p, R);
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(p[k] - ws.p_WE[k]));
    }
    if (!(worst <= 1e-14)) {
      std::fprintf(stderr, "armkin-pinocchio-bench: Pinocchio's end frame differs from armkin's by %.3g m (> 1e-14)\n", worst);
      return 1;
    }

    const InTurns fk = in_turns(
        kPoses, kRounds,
        [&](int i) {
          forward_kinematics_end(chain, &q[i * n], ws);
          g_sink = ws.p_WE[0];
        },
        [&](int i) {
          pin.fk(&q[i * n], p, R);
          g_sink = p[0];
        });
    std::vector<double> jacp(3 * n), jacr(3 * n), jac(6 * n);
    const InTurns jacobian_t = in_turns(
        kPoses, kRounds,
        [&](int i) {
          forward_kinematics(chain, &q[i * n], ws);
          jacobian(chain, ws, jacp.data(), jacr.data());
          g_sink = jacp[0];
        },
        [&](int i) {
          pin.jacobian(&q[i * n], jac.data());
          g_sink = jac[0];
        });

    // Inverse dynamics, checked first like the FK: relative to max(1 N m, the pose's largest torque).
    std::vector<double> qd(kPoses * n), qdd(kPoses * n), tau(n), tau_pin(n);
    for (int i = 0; i < kPoses * n; ++i) {
      qd[i] = rng.uniform(-3, 3);
      qdd[i] = rng.uniform(-10, 10);
    }
    DynamicsWorkspace dyn(chain);
    double worst_rne = 0;
    for (int i = 0; i < kPoses; ++i) {
      for (int pass = 0; pass < 2; ++pass) {
        if (pass == 0) {
          inverse_dynamics(chain, dyn, &q[i * n], &qd[i * n], &qdd[i * n], tau.data());
          pin.rne(&q[i * n], &qd[i * n], &qdd[i * n], tau_pin.data());
        } else {
          gravity_torques(chain, dyn, &q[i * n], tau.data());
          pin.gravity(&q[i * n], tau_pin.data());
        }
        double scale = 1, diff = 0;
        for (int c = 0; c < n; ++c) {
          scale = std::max(scale, std::abs(tau[c]));
          diff = std::max(diff, std::abs(tau[c] - tau_pin[c]));
        }
        worst_rne = std::max(worst_rne, diff / scale);
      }
    }
    if (!(worst_rne <= 1e-9)) {
      std::fprintf(stderr, "armkin-pinocchio-bench: Pinocchio's torques differ from armkin's by %.3g relative (> 1e-9)\n",
                   worst_rne);
      return 1;
    }
    const InTurns rne = in_turns(
        kPoses, kRounds,
        [&](int i) {
          inverse_dynamics(chain, dyn, &q[i * n], &qd[i * n], &qdd[i * n], tau.data());
          g_sink = tau[0];
        },
        [&](int i) {
          pin.rne(&q[i * n], &qd[i * n], &qdd[i * n], tau_pin.data());
          g_sink = tau_pin[0];
        });
    const InTurns gravity = in_turns(
        kPoses, kRounds,
        [&](int i) {
          gravity_torques(chain, dyn, &q[i * n], tau.data());
          g_sink = tau[0];
        },
        [&](int i) {
          pin.gravity(&q[i * n], tau_pin.data());
          g_sink = tau_pin[0];
        });

    IkOptions options;
    options.tolerance = kTol;
    IkWorkspace iws(chain);
    IkResult out;
    const std::vector<double> zero(n, 0.0);
    int armkin_solved = 0, pin_solved = 0;
    std::vector<double> qi(n);
    for (const auto& t : targets) {
      solve_ik(chain, t, zero.data(), options, iws, out);
      armkin_solved += out.status == IkStatus::kSolved;
      qi = zero;
      pin_solved += pin.ik(t.p_WE.data(), kTol, kPinIterations, qi.data());
    }
    const InTurns ik = in_turns(
        kTargets, kIkRounds,
        [&](int i) {
          solve_ik(chain, targets[i], zero.data(), options, iws, out);
          g_sink = out.q[0];
        },
        [&](int i) {
          qi = zero;
          pin.ik(targets[i].p_WE.data(), kTol, kPinIterations, qi.data());
          g_sink = qi[0];
        });

    std::printf(
        "{\"model\": \"%s\", \"poses\": %d, \"targets\": %d, \"tolerance_m\": %g, \"fk_agreement_m\": %.3g,\n"
        " \"rounds\": %d, \"ik_rounds\": %d,\n"
        " \"pinocchio_version\": \"%s\", \"pinocchio_fk_ns\": %.2f, \"pinocchio_jacobian_ns\": %.2f,\n"
        " \"pinocchio_ik_us\": %.3f, \"pinocchio_ik_solved_fraction\": %.4f,\n"
        " \"pinocchio_rne_ns\": %.2f, \"pinocchio_gravity_ns\": %.2f, \"rne_agreement_relative\": %.3g,\n"
        " \"armkin_fk_ns\": %.2f, \"armkin_jacobian_ns\": %.2f, \"armkin_ik_us\": %.3f, \"armkin_ik_solved_fraction\": %.4f,\n"
        " \"armkin_rne_ns\": %.2f, \"armkin_gravity_ns\": %.2f,\n"
        " \"ratios\": {\"fk_vs_pinocchio\": %.3f, \"jacobian_vs_pinocchio\": %.3f, \"ik_vs_pinocchio\": %.3f,\n"
        "            \"rne_vs_pinocchio\": %.3f, \"gravity_vs_pinocchio\": %.3f}}\n",
        arm.model_path.c_str(), kPoses, kTargets, kTol, worst, kRounds, kIkRounds, peer::PinocchioArm::version().c_str(),
        fk.pin_ns, jacobian_t.pin_ns, ik.pin_ns / 1e3, double(pin_solved) / kTargets, rne.pin_ns, gravity.pin_ns, worst_rne,
        fk.armkin_ns, jacobian_t.armkin_ns, ik.armkin_ns / 1e3, double(armkin_solved) / kTargets, rne.armkin_ns,
        gravity.armkin_ns, fk.ratio, jacobian_t.ratio, ik.ratio, rne.ratio, gravity.ratio);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "armkin-pinocchio-bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
