// The SIMD builds of armkin's bulk kernels: the batch FK (across poses), the joint-space draws
// (RngLanes) and the voxel engine. Each picks the best build this CPU runs; the *_simd twins
// take one explicitly, so that a benchmark or a test can force a narrower build (the AVX2 path
// on an AVX-512 host).
#pragma once

#include <vector>

namespace armkin::detail {

// The batch FK's builds: kBaseline (SSE2, two lanes), kAvx2 (AVX2 + FMA, four), kAvx512
// (AVX-512F, eight). The single-pose kernel has baseline and AVX2 builds only.
enum class FkSimd { kBaseline, kAvx2, kAvx512 };
const char* to_string(FkSimd simd);  // "baseline", "avx2", "avx512"
FkSimd fk_many_simd();               // the build forward_kinematics_end_many runs on this CPU
bool fk_simd_available(FkSimd simd);
// The builds the batch FK runs on this CPU, narrowest first (kAvx2 needs FMA too).
std::vector<FkSimd> fk_many_simd_builds();

}  // namespace armkin::detail
