// The MuJoCo 3 oracle (Node + mujoco-js): the arrays it compiles, settle runs, every way the Node
// side can fail, and fk-diff / jacobian-diff --oracle mujoco3 on the upstream SO-101. Each Node call compiles
// the model again (~3 s for the upstream meshes), so each test makes as few calls as it can.
#include "armkin/mujoco/oracle3.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/random.hpp"
#include "armkin/stats.hpp"
#include "cli_helpers.hpp"
#include "mujoco_fixture.hpp"
#include "oracle3_skip.hpp"

namespace armkin::test {
namespace {

namespace fs = std::filesystem;


// The unedited upstream SO-101, which MuJoCo 2.2 cannot load ("" when absent).
std::string upstream_so101() {
  const std::string p = ARMKIN_SOURCE_DIR "/../shared/models/so101-menagerie/scene.xml";
  return fs::exists(p) ? p : "";
}

#define SKIP_WITHOUT_UPSTREAM()                                                       \
  do {                                                                                \
    SKIP_WITHOUT_ORACLE();                                                            \
    if (upstream_so101().empty()) GTEST_SKIP() << "upstream SO-101 model not present"; \
  } while (0)

// Sets an environment variable for one scope, restoring the old value afterwards.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      setenv(name, value, 1);
    else
      unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      setenv(name_.c_str(), old_->c_str(), 1);
    else
      unsetenv(name_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

// A fake `node`: an executable shell script with the given body.
std::string fake_node(const std::string& body) {
  const std::string path = write_temp_xml("#!/bin/sh\n" + body + "\n", "fake-node");
  ::chmod(path.c_str(), 0755);
  return path;
}

// The InputError message of f(), or "" when it does not throw one.
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_one_line(const std::string& msg, const std::string& needle) {
  EXPECT_NE(msg.find(needle), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

// ---- the arrays MuJoCo 3 compiles ----------------------------------------------------------

void expect_near_all(const std::vector<double>& a, const std::vector<double>& b, const char* field) {
  ASSERT_EQ(a.size(), b.size()) << field;
  EXPECT_LE(max_abs_diff(a.data(), b.data(), static_cast<int>(a.size())), 1e-15) << field;
}

// The models MuJoCo 2.2 can load compile to the same kinematic arrays in MuJoCo 3.3.8, and
// MuJoCo 3's answers for them agree with MuJoCo 2.2's to rounding.
TEST(Oracle3, ArraysAndAnswersMatchMujoco2OnMujoco2Models) {
  SKIP_WITHOUT_ORACLE();
  std::vector<std::string> models{embedded_so101()};
  if (!reference_so101().empty()) models.push_back(reference_so101());
  for (const auto& path : models) {
    SCOPED_TRACE(path);
    mj::ModelPtr native = mj::load_model(path);
    mj::DataPtr data = mj::make_data(native.get());
    oracle3::Model from2;
    from2.path = path;
    from2.arrays = mj::kinematic_arrays(native.get());
    const Chain chain = extract_chain(from2.arrays, ChainSpec{});

    Rng rng(3);
    const int n = chain.dof(), poses = 20;
    std::vector<double> qs(static_cast<size_t>(poses) * n);
    for (int k = 0; k < poses; ++k) sample_q(chain, rng, qs.data() + k * n);
    oracle3::Model from3;
    const auto refs3 = oracle3::references(from2, chain, qs, &from3);  // one Node call

    const KinematicArrays &a = from2.arrays, &b = from3.arrays;
    EXPECT_EQ(from3.mujoco_version, "3.3.8");
    EXPECT_EQ(a.nq, b.nq);
    EXPECT_EQ(a.nv, b.nv);
    EXPECT_EQ(a.nbody, b.nbody);
    EXPECT_EQ(a.njnt, b.njnt);
    EXPECT_EQ(a.nsite, b.nsite);
    EXPECT_EQ(a.body_names, b.body_names);
    EXPECT_EQ(a.jnt_names, b.jnt_names);
    EXPECT_EQ(a.site_names, b.site_names);
    EXPECT_EQ(a.body_parentid, b.body_parentid);
    EXPECT_EQ(a.body_jntadr, b.body_jntadr);
    EXPECT_EQ(a.body_jntnum, b.body_jntnum);
    EXPECT_EQ(a.jnt_type, b.jnt_type);
    EXPECT_EQ(a.jnt_bodyid, b.jnt_bodyid);
    EXPECT_EQ(a.jnt_qposadr, b.jnt_qposadr);
    EXPECT_EQ(a.jnt_dofadr, b.jnt_dofadr);
    EXPECT_EQ(a.jnt_limited, b.jnt_limited);
    EXPECT_EQ(a.site_bodyid, b.site_bodyid);
    expect_near_all(a.body_pos, b.body_pos, "body_pos");
    expect_near_all(a.body_quat, b.body_quat, "body_quat");
    expect_near_all(a.jnt_axis, b.jnt_axis, "jnt_axis");
    expect_near_all(a.jnt_pos, b.jnt_pos, "jnt_pos");
    expect_near_all(a.jnt_range, b.jnt_range, "jnt_range");
    expect_near_all(a.qpos0, b.qpos0, "qpos0");
    expect_near_all(a.site_pos, b.site_pos, "site_pos");
    expect_near_all(a.site_quat, b.site_quat, "site_quat");

    ASSERT_EQ(refs3.size(), static_cast<size_t>(poses));
    mj::ReferencePose ref2;
    double pos = 0, rot = 0, jac = 0;
    for (int k = 0; k < poses; ++k) {
      mj::reference(native.get(), data.get(), chain, qs.data() + k * n, true, ref2);
      pos = std::max(pos, norm(sub(ref2.p_WE, refs3[k].p_WE)));
      rot = std::max(rot, max_abs_diff(ref2.R_WE.data(), refs3[k].R_WE.data(), 9));
      jac = std::max({jac, max_abs_diff(ref2.jacp.data(), refs3[k].jacp.data(), 3 * n),
                      max_abs_diff(ref2.jacr.data(), refs3[k].jacr.data(), 3 * n)});
      ASSERT_EQ(refs3[k].p_WB.size(), chain.bodies().size());
    }
    EXPECT_LE(pos, 1e-15);
    EXPECT_LE(rot, 1e-14);
    EXPECT_LE(jac, 1e-14);
  }
}

// A one-joint arm with a position servo: compiles in a moment, for the failure tests.
const char* kTinyArm =
    "<mujoco><worldbody><geom name='floor' type='plane' size='1 1 0.1'/>"
    "<body name='link' pos='0 0 0.5'><joint name='hinge' axis='0 1 0'/><geom type='capsule' size='0.05' fromto='0 0 0 0.3 0 0'/>"
    "<site name='tip' pos='0.3 0 0'/></body></worldbody>"
    "<actuator><position joint='hinge' kp='50'/></actuator></mujoco>";

// ---- settle runs ---------------------------------------------------------------------------

TEST(Oracle3, SettleRunHoldsAPoseAndReportsTheFloor) {
  SKIP_WITHOUT_ORACLE();
  oracle3::SettleRequest req;
  // At rest in the zero pose, and a run that starts from a pose and is given no steps.
  req.runs.push_back({std::vector<double>(6, 0.0), {}, 400});
  req.runs.push_back({std::vector<double>(6, 0.0), {0.3, -0.2, 0.4, 0.1, 0, 0}, 0});
  // Shoulder forward, elbow back, wrist down: the gripper is driven into the floor.
  req.runs.push_back({{0, 1.5, -1.5, 1.5, 0, 0}, {}, 400});
  req.floor_geom = "floor";
  const auto reply = oracle3::settle(embedded_so101(), ChainSpec{}, req);
  ASSERT_EQ(reply.runs.size(), 3u);
  ASSERT_TRUE(reply.runs[2].floor_checked);
  EXPECT_TRUE(reply.runs[2].floor_contact);
  EXPECT_GT(reply.runs[2].floor_contacts, 0);
  EXPECT_LT(reply.runs[2].deepest_m, 0.0);
  EXPECT_LT(reply.runs[2].p_WE[2], 0.05);
  EXPECT_EQ(reply.runs[0].floor_contacts, 0);
  EXPECT_EQ(reply.runs[0].self_contacts, 0);
  EXPECT_EQ(reply.model.actuators.nu, 6);
  EXPECT_NEAR(reply.runs[0].time, 400 * reply.model.timestep, 1e-12);
  EXPECT_LT(reply.runs[0].speed, 1e-3);
  ASSERT_TRUE(reply.runs[0].floor_checked);
  EXPECT_FALSE(reply.runs[0].floor_contact);
  // With no steps, the reported end frame is FK at the start pose: MuJoCo 3 kinematics.
  const Chain chain = extract_chain(reply.model.arrays, ChainSpec{});
  FkWorkspace ws(chain);
  const std::vector<double> q{0.3, -0.2, 0.4, 0.1, 0};
  forward_kinematics(chain, q.data(), ws);
  EXPECT_LE(norm(sub(ws.p_WE, reply.runs[1].p_WE)), 1e-15);
  EXPECT_EQ(reply.runs[1].time, 0.0);
}

TEST(Oracle3, SettleRejectsAWrongCtrlLength) {
  SKIP_WITHOUT_ORACLE();
  oracle3::SettleRequest req;
  req.runs.push_back({std::vector<double>(2, 0.0), {}, 10});
  ChainSpec end;
  end.site = "tip";
  expect_one_line(input_error([&] { oracle3::settle(write_temp_xml(kTinyArm), end, req); }),
                  "settle.runs[0].ctrl must be an array of 1 numbers");
}

// ---- failures ------------------------------------------------------------------------------

TEST(Oracle3, ModelMujoco3RejectsIsOneLine) {
  SKIP_WITHOUT_ORACLE();
  const std::string bad = write_temp_xml("<mujoco><worldbody><body><joint foo='1'/><geom size='0.1'/></body></worldbody></mujoco>");
  const std::string msg = input_error([&] { oracle3::load(bad); });
  expect_one_line(msg, "MuJoCo 3 oracle: MuJoCo rejected the model");
  EXPECT_NE(msg.find("foo"), std::string::npos) << msg;
  expect_one_line(input_error([] { oracle3::load("/no/such/model.xml"); }), "model file not found: /no/such/model.xml");
}

TEST(Oracle3, UnknownSiteOrFloorIsOneLine) {
  SKIP_WITHOUT_ORACLE();
  oracle3::SettleRequest req;
  req.runs.push_back({std::vector<double>(1, 0.0), {}, 1});
  ChainSpec end;
  end.site = "nope";
  expect_one_line(input_error([&] { oracle3::settle(write_temp_xml(kTinyArm), end, req); }), "unknown site: nope");
  end.site = "tip";
  req.floor_geom = "ground";
  expect_one_line(input_error([&] { oracle3::settle(write_temp_xml(kTinyArm), end, req); }), "unknown geom: ground");
}

TEST(Oracle3, BadNodeInstallationsAreOneLine) {
  {
    ScopedEnv env("ARMKIN_NODE", "/no/such/node");
    expect_one_line(input_error([] { oracle3::load(embedded_so101()); }), "ARMKIN_NODE='/no/such/node' is not an executable file");
  }
  {
    ScopedEnv env("ARMKIN_NODE", nullptr), path("PATH", "/nonexistent-dir");
    expect_one_line(input_error([] { oracle3::node_executable(); }),
                    "node not found on PATH; install Node.js (scripts/setup.sh does)");
  }
  // The node process is no oracle (it exits at once, without reading its request).
  {
    ScopedEnv env("ARMKIN_NODE", "/bin/false");
    expect_one_line(input_error([] { oracle3::load(embedded_so101()); }), "failed with exit code 1 and no message");
  }
  // It dies from a signal: reported, not waited on forever.
  {
    const std::string node = fake_node("kill -9 $$");
    ScopedEnv env("ARMKIN_NODE", node.c_str());
    expect_one_line(input_error([] { oracle3::load(embedded_so101()); }), "died from signal 9");
  }
  // It answers, but not with JSON.
  {
    const std::string node = fake_node("cat >/dev/null; echo hello");
    ScopedEnv env("ARMKIN_NODE", node.c_str());
    expect_one_line(input_error([] { oracle3::load(embedded_so101()); }), "its output is not one JSON object");
  }
  // Node cannot import mujoco-js (what Node prints when node_modules is missing).
  {
    const std::string node = fake_node(
        "echo 'node:internal/modules/esm/resolve:853' >&2; echo '  throw new ERR_MODULE_NOT_FOUND' >&2; echo >&2;"
        "echo \"Error [ERR_MODULE_NOT_FOUND]: Cannot find package 'mujoco-js' imported from x\" >&2; exit 1");
    ScopedEnv env("ARMKIN_NODE", node.c_str());
    expect_one_line(input_error([] { oracle3::load(embedded_so101()); }), "mujoco-js is not installed");
  }
  // The oracle's own one-line error passes through.
  {
    const std::string node = fake_node("cat >/dev/null; echo 'error: something specific' >&2; exit 2");
    ScopedEnv env("ARMKIN_NODE", node.c_str());
    expect_one_line(input_error([] { oracle3::load(embedded_so101()); }), "MuJoCo 3 oracle: something specific");
  }
}

// ---- the command line ----------------------------------------------------------------------

// Acceptance: 2000 poses of the unedited upstream model through MuJoCo 3.3.8.
TEST(Oracle3Command, FkDiffOnUpstreamSo101Within1e15Over2000Poses) {
  SKIP_WITHOUT_UPSTREAM();
  const RunResult r = run_armkin("fk-diff --oracle mujoco3 --poses 2000 --per-body --json --model " + upstream_so101());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["oracle"], "mujoco 3.3.8");
  EXPECT_EQ(j["mujoco_version"], "3.3.8");
  EXPECT_EQ(j["poses"], 2000);
  EXPECT_EQ(j["joints"].size(), 5u);
  EXPECT_LE(j["worst_position_m"].get<double>(), 1e-15);
  // Measured 3.7e-16 m and 2.0e-15: MuJoCo 3 skips renormalising near-unit quaternions and its
  // wasm libm rounds sin/cos differently (docs/mujoco3.md), so the gap is rounding, not zero.
  EXPECT_LE(j["worst_rotation"].get<double>(), 1e-14);
  ASSERT_EQ(j["per_body"].size(), 7u);
  EXPECT_EQ(j["per_body"][0]["position_m"].get<double>(), 0.0);  // the fixed base: identical bits
  EXPECT_EQ(j["per_body"][6]["frame"], "gripperframe");
}

TEST(Oracle3Command, JacobianDiffOnUpstreamSo101Within1e14) {
  SKIP_WITHOUT_UPSTREAM();
  const RunResult r = run_armkin("jacobian-diff --oracle mujoco3 --poses 200 --json --model " + upstream_so101());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["oracle"], "mujoco 3.3.8");
  EXPECT_EQ(j["mujoco_version"], "3.3.8");
  EXPECT_LE(j["worst_position_jacobian"].get<double>(), 1e-14);
  EXPECT_LE(j["worst_rotation_jacobian"].get<double>(), 1e-14);
  EXPECT_LE(j["worst_complex_step"].get<double>(), 1e-14);
}

TEST(Oracle3Command, DefaultOracleKeepsTheJsonUnchanged) {
  const RunResult r = run_armkin("fk-diff --poses 20 --json --oracle mujoco2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(r.json().contains("oracle"));
  EXPECT_EQ(r.json()["mujoco_kernel"]["worst_position_m"].get<double>(), 0.0);
  EXPECT_LE(r.json()["worst_position_m"].get<double>(), 1e-15);
}

TEST(Oracle3Command, BadInput) {
  expect_bad_input("fk-diff --oracle mujoco4", "unknown oracle 'mujoco4'; oracles: mujoco2, mujoco3");
  expect_bad_input("jacobian-diff --oracle mj3", "unknown oracle 'mj3'; oracles: mujoco2, mujoco3");
  {
    ScopedEnv env("ARMKIN_NODE", "/no/such/node");
    expect_bad_input("fk-diff --oracle mujoco3 --poses 5", "ARMKIN_NODE='/no/such/node' is not an executable file");
  }
  if (oracle_missing().empty()) {
    const std::string bad = write_temp_xml("<mujoco><worldbody><body><geom type='nope' size='0.1'/></body></worldbody></mujoco>");
    expect_bad_input("fk-diff --oracle mujoco3 --model " + bad, "MuJoCo rejected the model");
  }
}

}  // namespace
}  // namespace armkin::test
