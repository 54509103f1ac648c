// libFuzzer target, structure-aware: model loading plus chain extraction. The input is a recipe
// (fuzz/recipe.hpp), one line per body, joint or site, so the fuzzer chooses the numbers and
// attributes of a valid MJCF (pos, quat, euler, axisangle, axis, range, ref, joint types,
// nesting; NaN, inf, huge and tiny values) instead of raw bytes that MuJoCo's parser rejects.
// A failure is a crash, a hang (a replicated model the size bound let through), or armkin
// accepting a model and then producing a non-finite or wrong number: every chain value must be
// finite, and FK at a few poses must be finite and match mj_kinematics (the MuJoCo-order kernel
// to rounding, the fast kernel to 1e-9 of the chain's size).
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

#include "armkin/chain.hpp"
#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/model_io.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/messages.hpp"
#include "armkin/random.hpp"
#include "recipe.hpp"

namespace {

bool finite(const double* v, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}
template <class A>
bool finite(const A& a) {
  return finite(a.data(), a.size());
}

void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "model_fuzz: %s\n", what);
    __builtin_trap();
  }
}

std::string temp_path() {
  char name[] = "/tmp/armkin-model-fuzz-XXXXXX";
  const int fd = mkstemp(name);
  if (fd >= 0) close(fd);
  return std::string(name) + "";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = temp_path();
  const armkin::fuzz::Recipe recipe = armkin::fuzz::parse_recipe(std::string(reinterpret_cast<const char*>(data), size));
  {
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    const std::string xml = armkin::fuzz::to_mjcf(recipe);
    std::fwrite(xml.data(), 1, xml.size(), f);
    std::fclose(f);
  }
  // The text check every loader runs first (read_model_file): a model that multiplies
  // (<replicate>) and is refused there never reaches MuJoCo's compiler; one that passes must
  // compile within the time limit. Models without a replicate go on to MuJoCo as they are, so
  // that the checks of the compiled numbers are fuzzed on their own.
  try {
    armkin::read_model_file(path);
  } catch (const armkin::InputError& e) {
    require(std::string(e.what()).find('\n') == std::string::npos, "an error message of more than one line");
    if (recipe.replicates()) return 0;
  }
  armkin::mj::MessageSink sink;  // MuJoCo's warnings collected, its errors thrown
  armkin::mj::ModelPtr model;
  armkin::Chain chain;
  try {
    model = armkin::mj::load_model(path);
    armkin::ChainSpec spec;
    if (recipe.has_site)
      spec.site = "tip";
    else
      spec.body = recipe.last_body_name();
    chain = armkin::extract_chain(armkin::mj::kinematic_arrays(model.get()), spec);
  } catch (const armkin::InputError& e) {
    require(std::string(e.what()).find('\n') == std::string::npos, "an error message of more than one line");
    return 0;
  }

  // Accepted: every number of the chain is finite, and so is every derived transform.
  double scale = 1;
  for (const auto& b : chain.bodies()) {
    require(finite(b.pos) && finite(b.quat), "a body offset is not finite");
    scale += std::fabs(b.pos[0]) + std::fabs(b.pos[1]) + std::fabs(b.pos[2]);
  }
  for (const auto& j : chain.joints()) {
    require(finite(j.axis) && finite(j.pos) && std::isfinite(j.qpos0) && std::isfinite(j.lower) &&
                std::isfinite(j.upper),
            "a joint value is not finite");
    scale += std::fabs(j.pos[0]) + std::fabs(j.pos[1]) + std::fabs(j.pos[2]);
    if (j.type == armkin::JointType::kSlide)
      scale += std::fabs(j.qpos0) + (j.limited ? std::fabs(j.lower) + std::fabs(j.upper) : armkin::kUnlimitedSlide);
  }
  require(finite(chain.end().pos) && finite(chain.end().quat), "the end frame is not finite");
  scale += std::fabs(chain.end().pos[0]) + std::fabs(chain.end().pos[1]) + std::fabs(chain.end().pos[2]);
  for (const auto& f : chain.frames()) require(finite(f.F.R) && finite(f.F.p), "a joint frame is not finite");
  require(finite(chain.tip().R) && finite(chain.tip().p), "the tip transform is not finite");

  // FK at a few poses, both kernels, against mj_kinematics.
  armkin::mj::DataPtr d = armkin::mj::make_data(model.get());
  armkin::FkWorkspace fast(chain), exact(chain);
  armkin::mj::ReferencePose ref;
  armkin::Rng rng(size);
  std::vector<double> q(chain.dof());
  for (int k = 0; k < 4; ++k) {
    armkin::sample_q(chain, rng, q.data());
    require(finite(q.data(), q.size()), "a sampled pose is not finite");
    require(armkin::forward_kinematics(chain, q.data(), fast) == armkin::FkStatus::kOk, "FK refused its workspace");
    armkin::forward_kinematics(chain, q.data(), exact, armkin::FkKernel::kMujoco);
    require(finite(fast.p_WE) && finite(fast.R_WE), "fast FK is not finite");
    require(finite(exact.p_WE) && finite(exact.R_WE), "MuJoCo-order FK is not finite");
    armkin::mj::reference(model.get(), d.get(), chain, q.data(), false, ref);
    for (int i = 0; i < 3; ++i) {
      require(std::fabs(exact.p_WE[i] - ref.p_WE[i]) <= 1e-12 * scale, "MuJoCo-order FK differs from mj_kinematics");
      require(std::fabs(fast.p_WE[i] - ref.p_WE[i]) <= 1e-9 * scale, "fast FK differs from mj_kinematics");
    }
    for (int i = 0; i < 9; ++i) {
      require(std::fabs(exact.R_WE[i] - ref.R_WE[i]) <= 1e-12, "MuJoCo-order rotation differs from mj_kinematics");
      require(std::fabs(fast.R_WE[i] - ref.R_WE[i]) <= 1e-9, "fast rotation differs from mj_kinematics");
    }
  }
  return 0;
}
