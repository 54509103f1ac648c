#include "mujoco_fixture.hpp"

#include <mujoco/mujoco.h>

#include <sys/stat.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "armkin/random.hpp"
#include "armkin/text.hpp"
#include "temp_dir.hpp"

namespace armkin::test {

namespace {
void on_warning(const char* msg) { ADD_FAILURE() << "MuJoCo warning: " << msg; }
void on_error(const char* msg) {
  ADD_FAILURE() << "MuJoCo error: " << msg;
  std::abort();  // mju_error must not return
}
class MujocoEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { install_mujoco_handlers(); }
};
[[maybe_unused]] auto* const kEnvironment = ::testing::AddGlobalTestEnvironment(new MujocoEnvironment);

struct TempRoot {
  std::filesystem::path path = std::filesystem::temp_directory_path() / ("armkin-test-" + std::to_string(getpid()));
  pid_t owner = getpid();
  ~TempRoot() {
    const char* keep = std::getenv("ARMKIN_KEEP_TEST_FILES");
    if (getpid() != owner || (keep && *keep)) return;  // a forked child leaves its parent's files alone
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};
}  // namespace

std::filesystem::path test_temp_dir() {
  static TempRoot root;  // destroyed at exit, after the last test
  std::filesystem::create_directories(root.path);
  return root.path;
}

RefusedTargets refused_targets(const std::string& name, const std::string& extension) {
  RefusedTargets t{test_temp_dir() / name, {}};
  std::filesystem::remove_all(t.dir);
  std::filesystem::create_directories(t.dir / "folder");
  const std::filesystem::path fifo = t.dir / ("fifo" + extension);
  if (mkfifo(fifo.c_str(), 0600) != 0) ADD_FAILURE() << "mkfifo " << fifo;
  t.targets = {{fifo.string(), " is not a regular file: it is a FIFO"},
               {(t.dir / "folder").string(), " is not a regular file: it is a directory; give a file name"},
               {(t.dir / "no" / ("x" + extension)).string(), ": the folder " + (t.dir / "no").string() + " does not exist"},
               {"/dev/null", " is not a regular file: it is a character device"}};
  return t;
}

void install_mujoco_handlers() {
  mju_user_warning = on_warning;
  mju_user_error = on_error;
}

std::string write_temp_xml(const std::string& xml, const std::string& stem) {
  static std::atomic<int> counter{0};
  const auto path = test_temp_dir() / (stem + "-" + std::to_string(counter++) + ".xml");
  std::ofstream(path) << xml;
  return path.string();
}

armkin::mj::ModelPtr load_xml(const std::string& xml) {
  const std::string path = write_temp_xml(xml);
  try {
    return armkin::mj::load_model(path);
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what() << "\n" << xml;
    throw;
  }
}

std::string embedded_so101() { return ARMKIN_SOURCE_DIR "/models/so101/scene.xml"; }
FullAndShorter so101_full_and_shorter() {
  const auto m = mj::load_model(embedded_so101());
  const auto arrays = mj::kinematic_arrays(m.get());
  return {extract_chain(arrays, {}), extract_chain(arrays, {"", "lower_arm", {}})};
}
std::string arm6() { return ARMKIN_SOURCE_DIR "/models/arm6/scene.xml"; }
std::string reference_so101() {
  const std::string p = ARMKIN_SOURCE_DIR "/../shared/models/so101-mujoco2/scene.xml";
  return std::filesystem::exists(p) ? p : "";
}
std::string upstream_so101() {
  const std::string p = ARMKIN_SOURCE_DIR "/../shared/models/so101-menagerie/scene.xml";
  return std::filesystem::exists(p) ? p : "";
}

namespace {

std::string num(double v) { return format_g(v, 17); }

std::string vec(Rng& rng, double lo, double hi) {
  const double x = rng.uniform(lo, hi), y = rng.uniform(lo, hi), z = rng.uniform(lo, hi);  // drawn in this order
  return num(x) + " " + num(y) + " " + num(z);
}

// Non-normalised on purpose: MuJoCo normalises quats and axes at compile time.
std::string quat(Rng& rng) {
  const double w = rng.uniform(-1, 1), x = rng.uniform(-1, 1), y = rng.uniform(-1, 1), z = rng.uniform(0.2, 1);
  return num(w) + " " + num(x) + " " + num(y) + " " + num(z);
}

}  // namespace

std::string trap_model_xml(uint64_t seed, int min_joints) {
  Rng rng(seed * 7919 + 17);
  std::ostringstream x;
  x << "<mujoco model=\"trap" << seed << "\">\n"
    << "  <compiler angle=\"radian\"/>\n"
    << "  <worldbody>\n"
    // A free body before the arm: it takes qpos 0..6 and dofs 0..5, so address mistakes show.
    << "    <body name=\"distractor\" pos=\"1 1 1\"><freejoint name=\"float\"/>"
    << "<geom type=\"sphere\" size=\"0.05\"/></body>\n";
  const int nfixed = static_cast<int>(rng.uniform(0, 2.999));  // fixed bodies before the first joint
  const int nbodies = 3 + static_cast<int>(rng.uniform(0, 4.999));
  int depth = 0, joints = 0, jid = 0;
  auto open_body = [&](const std::string& name) {
    x << std::string(4 + 2 * depth, ' ') << "<body name=\"" << name << "\" pos=\"" << vec(rng, -0.2, 0.2)
      << "\" quat=\"" << quat(rng) << "\">\n";
    ++depth;
    x << std::string(4 + 2 * depth, ' ') << "<geom type=\"capsule\" size=\"0.01\" fromto=\"0 0 0 "
      << vec(rng, -0.05, 0.05) << "\"/>\n";
  };
  for (int f = 0; f < nfixed; ++f) open_body("fixed" + std::to_string(f));
  for (int b = 0; b < nbodies; ++b) {
    open_body("link" + std::to_string(b));
    // 0, 1 or 2 joints; the last body gets at least enough to reach min_joints.
    int nj = static_cast<int>(rng.uniform(0, 2.999));
    if (b == nbodies - 1) nj = std::max(nj, min_joints - joints);
    for (int k = 0; k < nj; ++k, ++joints) {
      const bool slide = rng.uniform() < 0.25;
      const double lo = slide ? rng.uniform(-0.2, -0.05) : rng.uniform(-2.5, -0.5);
      const double hi = slide ? rng.uniform(0.05, 0.2) : rng.uniform(0.5, 2.5);
      x << std::string(4 + 2 * depth, ' ') << "<joint name=\"j" << jid++ << "\" type=\"" << (slide ? "slide" : "hinge")
        << "\" axis=\"" << vec(rng, -1, 1) << "\" pos=\"" << vec(rng, -0.05, 0.05) << "\" ref=\""
        << num(rng.uniform(-0.5, 0.5) * (slide ? 0.1 : 1)) << "\" range=\"" << num(lo) << " " << num(hi)
        << "\" limited=\"true\"/>\n";
    }
    if (b == 1) {
      // A side branch with its own joint: unrelated to the path, it must not move the tip.
      x << std::string(4 + 2 * depth, ' ') << "<body name=\"side\" pos=\"0.1 0 0\"><joint name=\"side_hinge\" "
        << "axis=\"0 1 0\"/><geom type=\"sphere\" size=\"0.02\"/></body>\n";
    }
  }
  x << std::string(4 + 2 * depth, ' ') << "<site name=\"tip\" pos=\"" << vec(rng, -0.1, 0.1) << "\" quat=\""
    << quat(rng) << "\"/>\n";
  for (; depth > 0; --depth) x << std::string(2 + 2 * depth, ' ') << "</body>\n";
  x << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

}  // namespace armkin::test
