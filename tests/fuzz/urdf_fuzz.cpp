// libFuzzer target, structure-aware: URDF loading through both readers (MuJoCo's URDF path, as
// every --model goes, and urdfdom's, --reader urdfdom). The input is a recipe, one joint a line:
//   TYPE PARENT X Y Z R P Y AX AY AZ LIMIT LOWER UPPER MIMIC
// a joint from link PARENT (taken modulo the links so far: always a tree) to a new link, with its
// origin xyz / rpy, axis, LIMIT 0 (no <limit>) or 1, and MIMIC 1 for a <mimic> of the first
// joint. TYPE is copied as written (revolute, Revolute, ball, banana, ...: MuJoCo 2.2.2 crashed
// on an unknown one), numbers too ("nan", "inf", "1e999" reach the text checks). A failure is a
// crash, a hang, an error of more than one line, or an accepted model with a non-finite chain
// value or FK result.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <unistd.h>

#include "armkin/chain.hpp"
#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/messages.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/random.hpp"
#include "armkin/urdf.hpp"
#include "recipe.hpp"

namespace {

void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "urdf_fuzz: %s\n", what);
    __builtin_trap();
  }
}

bool finite(const double* v, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

std::string temp_path() {
  char name[] = "/tmp/armkin-urdf-fuzz-XXXXXX";
  const int fd = mkstemp(name);
  if (fd >= 0) close(fd);
  return std::string(name) + ".urdf";
}

// The URDF of a recipe, and the name of its last link.
std::string to_urdf(const std::string& text, std::string& last_link) {
  using armkin::fuzz::number_token;
  std::istringstream lines(text);
  std::string line, links = "  <link name=\"l0\"/>\n", joints;
  int n = 0;
  while (std::getline(lines, line) && n < 16) {
    std::istringstream in(line);
    std::string type, t;
    if (!(in >> type)) continue;
    type = number_token(type);  // letters, digits, . + -: an attribute value that stays XML
    if (type == "0") type = "";
    long parent = 0;
    if (in >> t) parent = std::strtol(t.c_str(), nullptr, 10);
    parent = ((parent % (n + 1)) + (n + 1)) % (n + 1);
    std::string v[9];
    for (auto& s : v) s = (in >> t) ? number_token(t) : "0";
    const bool limit = !(in >> t) || t != "0";
    std::string lower = (in >> t) ? number_token(t) : "-1", upper = (in >> t) ? number_token(t) : "1";
    const bool mimic = (in >> t) && t == "1" && n > 0;
    ++n;
    const std::string child = "l" + std::to_string(n);
    links += "  <link name=\"" + child + "\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" "
             "iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"/></inertial></link>\n";
    joints += "  <joint name=\"j" + std::to_string(n) + "\" type=\"" + type + "\">\n    <parent link=\"l" +
              std::to_string(parent) + "\"/><child link=\"" + child + "\"/>\n    <origin xyz=\"" + v[0] + " " + v[1] + " " +
              v[2] + "\" rpy=\"" + v[3] + " " + v[4] + " " + v[5] + "\"/>\n    <axis xyz=\"" + v[6] + " " + v[7] + " " +
              v[8] + "\"/>\n";
    if (limit)
      joints += "    <limit lower=\"" + lower + "\" upper=\"" + upper + "\" effort=\"1\" velocity=\"1\"/>\n";
    if (mimic) joints += "    <mimic joint=\"j1\" multiplier=\"1\" offset=\"0\"/>\n";
    joints += "  </joint>\n";
    last_link = child;
  }
  if (n == 0) last_link = "l0";
  return "<robot name=\"fuzz\">\n" + links + joints + "</robot>\n";
}

void check_chain(const armkin::Chain& chain, uint64_t seed) {
  for (const auto& b : chain.bodies()) require(finite(b.pos.data(), 3) && finite(b.quat.data(), 4), "a body offset is not finite");
  for (const auto& j : chain.joints())
    require(finite(j.axis.data(), 3) && std::isfinite(j.lower) && std::isfinite(j.upper), "a joint value is not finite");
  armkin::FkWorkspace ws(chain);
  armkin::Rng rng(seed);
  std::vector<double> q(chain.dof());
  for (int k = 0; k < 3; ++k) {
    armkin::sample_q(chain, rng, q.data());
    armkin::forward_kinematics(chain, q.data(), ws);
    require(finite(ws.p_WE.data(), 3) && finite(ws.R_WE.data(), 9), "FK of an accepted URDF is not finite");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = temp_path();
  std::string last;
  const std::string xml = to_urdf(std::string(reinterpret_cast<const char*>(data), size), last);
  {
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(xml.data(), 1, xml.size(), f);
    std::fclose(f);
  }
  armkin::ChainSpec spec;
  spec.body = last;
  armkin::mj::MessageSink sink;
  // The MuJoCo path (every --model); its text checks run first, so urdfdom reads only what they
  // accepted, as --reader urdfdom does (MuJoCo loads the reference from the same file).
  try {
    const armkin::mj::Arm arm = armkin::mj::load_arm(path, spec);
    check_chain(arm.chain, size);
  } catch (const armkin::InputError& e) {
    require(std::string(e.what()).find('\n') == std::string::npos, "an error message of more than one line");
    return 0;
  }
  try {
    check_chain(armkin::extract_chain(armkin::urdf::read_urdf(path), spec), size + 1);
  } catch (const armkin::InputError& e) {
    require(std::string(e.what()).find('\n') == std::string::npos, "an error message of more than one line");
  }
  return 0;
}
