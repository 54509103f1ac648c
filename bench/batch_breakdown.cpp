// Where the batch FK kernel's time goes, per pose (#29, docs/speed.md "Where the batch kernel's
// time goes"): the whole kernel in each build, and its parts on their own, built as the kernel
// builds them: the sines and cosines of the SO-101's five angles (minimax with FMA, as the batch
// kernel runs them; Taylor with and without FMA, as the single-pose kernel's are), and the
// transposes of q into one vector per coordinate and of the positions back. Prints the thread's
// CPU time per pose. This VM gives perf no hardware counters; for instruction counts, link it
// against Debian's MuJoCo 2.2.2 instead (-lmujoco and a core library built with
// -DARMKIN_MUJOCO=system: valgrind stops in an instruction of PyPI's MuJoCo 4.2) and run
//   valgrind --tool=callgrind build/batch_breakdown fk2 3   (and 1: the difference is the kernel's)
// (valgrind decodes the AVX2 + FMA build, not the AVX-512F one).
// Not built by CMake (it needs the internal src/core/trig.hpp):
//   MJ=.venv/lib/python3.11/site-packages/mujoco
//   g++ -std=c++20 -O2 -DNDEBUG -ffp-contract=off -Iinclude -Isrc/core bench/batch_breakdown.cpp \
//     -o build/batch_breakdown build/libarmkin_mujoco.a build/libarmkin_core.a -ltinyxml2 \
//     -L$MJ -l:libmujoco.so.4.2.0 -Wl,-rpath,$PWD/$MJ -lpthread
//   build/batch_breakdown MODE 100   (MODE: fk fk512 fk2 fkbase cols512 cols2 trig8 trig8t trig4 trig4t
//                                     trig4nofma trans4 trans8)
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>
#include "armkin/fk.hpp"
#include "armkin/random.hpp"
#include "armkin/mujoco/model.hpp"
#include "trig.hpp"
using namespace armkin;
using L8 = double __attribute__((vector_size(64)));
using L8U = uint64_t __attribute__((vector_size(64)));
volatile double sink;
// The parts' bodies, one per lane type V (W doubles, U its mask): always inlined into each build's
// function below, so that they compile with its target and its FMA contraction.
template <class V, class U, int W>
__attribute__((always_inline)) inline void trig_lanes(const double* x, int groups, int dof, double* out, bool taylor) {
  V acc{};
  for (int g = 0; g < groups; ++g)
    for (int k = 0; k < dof; ++k) {
      V xv, s, c;
      std::memcpy(&xv, x + W * ((g * dof + k) & 1023), sizeof xv);
      if (taylor) sin_cos_lanes<V, U>(xv, s, c); else { U none{}, outside{}; sin_cos_lanes_minimax<V, U>(xv, s, c, none, outside); }
      acc += s + c;
    }
  std::memcpy(out, &acc, sizeof acc);
}
// The batch kernel's transposes alone: q rows into one vector per coordinate, and p back.
template <class V, int W>
__attribute__((always_inline)) inline void trans_lanes(const double* q, int count, int dof, double* p) {
  for (int i = 0; i < count; i += W) {
    V qv[32];
    for (int l = 0; l < W; ++l) {
      const double* ql = q + dof * (size_t)(i + l);
      for (int c = 0; c < dof; ++c) qv[c][l] = ql[c];
    }
    V a = qv[0] + qv[1], b = qv[1] + qv[2], cc = qv[2] + qv[dof - 1];
    for (int l = 0; l < W; ++l) { double* pl = p + 3 * (size_t)(i + l); pl[0] = a[l]; pl[1] = b[l]; pl[2] = cc[l]; }
  }
}
__attribute__((target("avx512f"), optimize("fp-contract=fast"), noinline)) void trig8(const double* x, int groups, int dof, double* out, bool taylor) {
  trig_lanes<L8, L8U, 8>(x, groups, dof, out, taylor);
}
__attribute__((target("avx512f"), noinline)) void trans8(const double* q, int count, int dof, double* p) {
  trans_lanes<L8, 8>(q, count, dof, p);
}
__attribute__((target("avx2,fma"), optimize("fp-contract=fast"), noinline)) void trig4(const double* x, int groups, int dof, double* out, bool taylor) {
  trig_lanes<Lanes4, Lanes4U, 4>(x, groups, dof, out, taylor);
}
__attribute__((target("avx2"), optimize("fp-contract=off"), noinline)) void trig4nofma(const double* x, int groups, int dof, double* out) {
  trig_lanes<Lanes4, Lanes4U, 4>(x, groups, dof, out, true);
}
__attribute__((target("avx2"), noinline)) void trans4(const double* q, int count, int dof, double* p) {
  trans_lanes<Lanes4, 4>(q, count, dof, p);
}
int main(int argc, char** argv) {
  const std::string mode = argv[1];
  const int n = std::atoi(argv[2]);
  const mj::Arm arm = mj::load_arm("models/so101/scene.xml", {});
  const Chain& chain = arm.chain;
  const int dof = chain.dof();
  const int count = 65536;
  std::vector<double> q((size_t)count * dof), p(3 * (size_t)count);
  Rng rng(1);
  for (int i = 0; i < count; ++i) sample_q(chain, rng, &q[(size_t)i * dof]);
  timespec t0, t1;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
  for (int r = 0; r < n; ++r) {
    if (mode == "fk") forward_kinematics_end_many(chain, q.data(), count, p.data(), nullptr);
    else if (mode == "fk512") detail::forward_kinematics_end_many_simd(chain, q.data(), count, p.data(), nullptr, detail::FkSimd::kAvx512);
    else if (mode == "fk2") detail::forward_kinematics_end_many_simd(chain, q.data(), count, p.data(), nullptr, detail::FkSimd::kAvx2);
    else if (mode == "fkbase") detail::forward_kinematics_end_many_simd(chain, q.data(), count, p.data(), nullptr, detail::FkSimd::kBaseline);
    else if (mode == "cols512" || mode == "cols2") {
      // The columns layout (the workspace's): q transposed once, outside the timing's loop body.
      static std::vector<double> qc = [&] {
        std::vector<double> t((size_t)count * dof);
        for (int i = 0; i < count; ++i)
          for (int c = 0; c < dof; ++c) t[(size_t)c * count + i] = q[(size_t)i * dof + c];
        return t;
      }();
      detail::forward_kinematics_end_columns_simd(chain, qc.data(), count, count, p.data(), p.data() + count,
                                                  p.data() + 2 * count, nullptr,
                                                  mode == "cols2" ? detail::FkSimd::kAvx2 : detail::FkSimd::kAvx512);
    }
    else if (mode == "trig8") trig8(q.data(), count / 8, dof, p.data(), false);
    else if (mode == "trig8t") trig8(q.data(), count / 8, dof, p.data(), true);
    else if (mode == "trig4") trig4(q.data(), count / 4, dof, p.data(), false);
    else if (mode == "trig4t") trig4(q.data(), count / 4, dof, p.data(), true);
    else if (mode == "trig4nofma") trig4nofma(q.data(), count / 4, dof, p.data());
    else if (mode == "trans4") trans4(q.data(), count, dof, p.data());
    else if (mode == "trans8") trans8(q.data(), count, dof, p.data());
    sink = p[0];
  }
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
  const double ns = ((t1.tv_sec - t0.tv_sec) * 1e9 + (t1.tv_nsec - t0.tv_nsec)) / (double(n) * count);
  std::printf("%s %.2f ns/pose (dof %d)\n", mode.c_str(), ns, dof);
}
