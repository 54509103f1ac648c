// Tests for the models shipped in models/.
//
// The project's mesh-free SO-101 (models/so101) must compile to the same kinematics, inertials,
// joint/actuator parameters, options and primitive collision geoms as the reference model that
// uses the published meshes (../shared/models/so101-mujoco2, read-only, outside the project).
// Any MuJoCo warning (user handler, compiler message or mjData warning counter) fails a test.
//
// Needs the compile definition ARMKIN_SOURCE_DIR (the project root, as a string literal).

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "require.hpp"

#ifndef ARMKIN_SOURCE_DIR
#error "ARMKIN_SOURCE_DIR must be defined (path of the project root)"
#endif

namespace {

constexpr const char* kEmbeddedScene = ARMKIN_SOURCE_DIR "/models/so101/scene.xml";
constexpr const char* kReferenceScene =
    ARMKIN_SOURCE_DIR "/../shared/models/so101-mujoco2/scene.xml";
constexpr const char* kArm6Scene = ARMKIN_SOURCE_DIR "/models/arm6/scene.xml";
constexpr double kTol = 1e-9;

// ---------------------------------------------------------------- RAII for MuJoCo objects

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// ---------------------------------------------------------------- MuJoCo message handlers

std::vector<std::string>& WarningLog() {
  static std::vector<std::string> log;
  return log;
}

void OnMujocoWarning(const char* msg) {
  WarningLog().emplace_back(msg ? msg : "");
  ADD_FAILURE() << "MuJoCo warning: " << (msg ? msg : "");
}

// mju_error must not return to MuJoCo, and C++ exceptions cannot unwind through it.
[[noreturn]] void OnMujocoError(const char* msg) {
  std::fprintf(stderr, "MuJoCo error (aborting the test binary): %s\n", msg ? msg : "");
  std::fflush(stderr);
  std::abort();
}

// Installs the handlers for the lifetime of a test and restores the previous ones.
class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    prev_warning_ = mju_user_warning;
    prev_error_ = mju_user_error;
    mju_user_warning = OnMujocoWarning;
    mju_user_error = OnMujocoError;
    WarningLog().clear();
  }
  void TearDown() override {
    EXPECT_TRUE(WarningLog().empty()) << WarningLog().size() << " MuJoCo warning(s)";
    mju_user_warning = prev_warning_;
    mju_user_error = prev_error_;
  }

  // Compiles an MJCF file; a compiler error or a compiler warning is a test failure.
  static ModelPtr Load(const std::string& path) {
    std::array<char, 1024> error{};
    ModelPtr m(mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size())));
    if (!m) {
      ADD_FAILURE() << "cannot compile " << path << ": " << error.data();
      return m;
    }
    // mj_loadXML returns compiler warnings in the error buffer of a model it did compile.
    EXPECT_EQ(error[0], '\0') << "compiler warning for " << path << ": " << error.data();
    return m;
  }

 private:
  void (*prev_warning_)(const char*) = nullptr;
  void (*prev_error_)(const char*) = nullptr;
};

// ---------------------------------------------------------------- comparison helpers

// Largest absolute difference seen per array group, printed at the end of the comparison.
class DiffLog {
 public:
  void Note(const std::string& group, double diff) {
    double& slot = max_[group];
    slot = std::max(slot, diff);
  }
  void Print() const {
    for (const auto& [group, diff] : max_) {
      std::printf("  max |embedded - reference| %-22s %.3g\n", group.c_str(), diff);
    }
  }

 private:
  std::map<std::string, double> max_;
};

std::string Name(const mjModel* m, mjtObj type, int id) {
  const char* name = mj_id2name(m, type, id);
  return name ? name : "";
}

// "body_pos[5][2] (wrist)": the array, the row and element, and the row's name if it has one.
std::string Where(const char* array, int i, int width, const mjModel* m, mjtObj type) {
  std::string where = std::string(array) + "[" + std::to_string(i / width) + "]";
  if (width > 1) where += std::string(1, '[') + std::to_string(i % width) + "]";
  if (type != mjOBJ_UNKNOWN) {
    const std::string name = Name(m, type, i / width);
    if (!name.empty()) where += " (" + name + ")";
  }
  return where;
}

template <typename T>
void ExpectArrayEq(const char* array, const T* a, const T* b, int count, int width,
                   const mjModel* m, mjtObj type, DiffLog& log, const char* group) {
  double maxdiff = 0;
  for (int i = 0; i < count * width; ++i) {
    EXPECT_EQ(a[i], b[i]) << Where(array, i, width, m, type);
    if (a[i] != b[i]) maxdiff = std::max(maxdiff, 1.0);
  }
  log.Note(group, maxdiff);
}

void ExpectArrayNear(const char* array, const mjtNum* a, const mjtNum* b, int count, int width,
                     const mjModel* m, mjtObj type, DiffLog& log, const char* group) {
  double maxdiff = 0;
  for (int i = 0; i < count * width; ++i) {
    EXPECT_NEAR(a[i], b[i], kTol) << Where(array, i, width, m, type);
    maxdiff = std::max(maxdiff, std::abs(a[i] - b[i]));
  }
  log.Note(group, maxdiff);
}

void ExpectNamesEq(const char* what, const mjModel* a, const mjModel* b, mjtObj type, int n) {
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(Name(a, type, i), Name(b, type, i)) << what << " name [" << i << "]";
  }
}

// Macros keep the array name, its row width and the object type naming its rows in one place.
// `e` is the embedded model, `r` the reference; both have the same count (checked before use).
#define ARMKIN_EQ(group, field, count, width, type) \
  ExpectArrayEq(#field, e->field, r->field, count, width, r, type, log, group)
#define ARMKIN_NEAR(group, field, count, width, type) \
  ExpectArrayNear(#field, e->field, r->field, count, width, r, type, log, group)

// Primitive collision geoms (not meshes, contype|conaffinity != 0) of each body, in order.
std::vector<std::vector<int>> CollisionPrimitivesPerBody(const mjModel* m) {
  std::vector<std::vector<int>> per_body(m->nbody);
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_MESH) continue;
    if ((m->geom_contype[g] | m->geom_conaffinity[g]) == 0) continue;
    per_body[m->geom_bodyid[g]].push_back(g);
  }
  return per_body;
}

void CompareGeom(const mjModel* e, int ge, const mjModel* r, int gr, DiffLog& log) {
  const std::string where = "geom " + std::to_string(gr) + " of the reference (\"" +
                            Name(r, mjOBJ_GEOM, gr) + "\", body " +
                            Name(r, mjOBJ_BODY, r->geom_bodyid[gr]) + ") vs embedded geom " +
                            std::to_string(ge) + ": ";
  auto near = [&](const char* array, const mjtNum* a, const mjtNum* b, int n) {
    double maxdiff = 0;
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(a[i], b[i], kTol) << where << array << "[" << i << "]";
      maxdiff = std::max(maxdiff, std::abs(a[i] - b[i]));
    }
    log.Note("geoms", maxdiff);
  };
  auto eq = [&](const char* array, int a, int b) {
    EXPECT_EQ(a, b) << where << array;
    log.Note("geoms", a == b ? 0.0 : 1.0);
  };
  EXPECT_EQ(Name(e, mjOBJ_GEOM, ge), Name(r, mjOBJ_GEOM, gr)) << where << "name";
  eq("geom_type", e->geom_type[ge], r->geom_type[gr]);
  eq("geom_contype", e->geom_contype[ge], r->geom_contype[gr]);
  eq("geom_conaffinity", e->geom_conaffinity[ge], r->geom_conaffinity[gr]);
  eq("geom_condim", e->geom_condim[ge], r->geom_condim[gr]);
  eq("geom_priority", e->geom_priority[ge], r->geom_priority[gr]);
  eq("geom_group", e->geom_group[ge], r->geom_group[gr]);
  near("geom_size", e->geom_size + 3 * ge, r->geom_size + 3 * gr, 3);
  near("geom_pos", e->geom_pos + 3 * ge, r->geom_pos + 3 * gr, 3);
  near("geom_quat", e->geom_quat + 4 * ge, r->geom_quat + 4 * gr, 4);
  near("geom_friction", e->geom_friction + 3 * ge, r->geom_friction + 3 * gr, 3);
  near("geom_solref", e->geom_solref + mjNREF * ge, r->geom_solref + mjNREF * gr, mjNREF);
  near("geom_solimp", e->geom_solimp + mjNIMP * ge, r->geom_solimp + mjNIMP * gr, mjNIMP);
#if mjVERSION_HEADER < 1000000  // geom_solmix is gone from mjModel in MuJoCo 4 (4002000 is 4.2.0)
  near("geom_solmix", e->geom_solmix + ge, r->geom_solmix + gr, 1);
#endif
  near("geom_margin", e->geom_margin + ge, r->geom_margin + gr, 1);
  near("geom_gap", e->geom_gap + ge, r->geom_gap + gr, 1);
}

bool StateIsFinite(const mjModel* m, const mjData* d) {
  auto finite = [](const mjtNum* v, int n) {
    return std::all_of(v, v + n, [](mjtNum x) { return std::isfinite(x); });
  };
  return finite(d->qpos, m->nq) && finite(d->qvel, m->nv) && finite(d->qacc, m->nv) &&
         finite(d->act, m->na) && finite(d->xpos, 3 * m->nbody);
}

void ExpectNoDataWarnings(const mjData* d) {
  for (int i = 0; i < mjNWARNING; ++i) {
    EXPECT_EQ(d->warning[i].number, 0) << "mjData warning " << i << " (info "
                                       << d->warning[i].lastinfo << ")";
  }
}

// Determinant of a 6x6 row-major matrix (LU with partial pivoting).
double Det6(std::array<double, 36> a) {
  double det = 1;
  for (int c = 0; c < 6; ++c) {
    int p = c;
    for (int r = c + 1; r < 6; ++r) {
      if (std::abs(a[6 * r + c]) > std::abs(a[6 * p + c])) p = r;
    }
    if (a[6 * p + c] == 0) return 0;
    if (p != c) {
      for (int k = 0; k < 6; ++k) std::swap(a[6 * p + k], a[6 * c + k]);
      det = -det;
    }
    det *= a[6 * c + c];
    for (int r = c + 1; r < 6; ++r) {
      const double f = a[6 * r + c] / a[6 * c + c];
      for (int k = c; k < 6; ++k) a[6 * r + k] -= f * a[6 * c + k];
    }
  }
  return det;
}

// ---------------------------------------------------------------- tests

class So101ModelTest : public MujocoTest {};

TEST_F(So101ModelTest, EmbeddedMatchesReference) {
  if (!std::filesystem::exists(kReferenceScene)) {
    ARMKIN_MISSING(std::string("reference model not found: ") + kReferenceScene);
  }
  ModelPtr embedded = Load(kEmbeddedScene);
  ModelPtr reference = Load(kReferenceScene);
  ASSERT_TRUE(embedded && reference);
  const mjModel* e = embedded.get();
  const mjModel* r = reference.get();
  DiffLog log;

  // sizes
  ASSERT_EQ(e->nbody, r->nbody);
  ASSERT_EQ(e->njnt, r->njnt);
  ASSERT_EQ(e->nq, r->nq);
  ASSERT_EQ(e->nv, r->nv);
  ASSERT_EQ(e->nu, r->nu);
  ASSERT_EQ(e->na, r->na);
  ASSERT_EQ(e->nsite, r->nsite);
  EXPECT_EQ(e->nmesh, 0) << "the embedded model must not use meshes";
  EXPECT_EQ(e->njmax, r->njmax);
  EXPECT_EQ(e->nconmax, r->nconmax);

  // bodies: tree and frames
  ExpectNamesEq("body", e, r, mjOBJ_BODY, r->nbody);
  ARMKIN_EQ("bodies (tree)", body_parentid, r->nbody, 1, mjOBJ_BODY);
  ARMKIN_EQ("bodies (tree)", body_rootid, r->nbody, 1, mjOBJ_BODY);
  ARMKIN_EQ("bodies (tree)", body_weldid, r->nbody, 1, mjOBJ_BODY);
  ARMKIN_EQ("bodies (tree)", body_jntnum, r->nbody, 1, mjOBJ_BODY);
  ARMKIN_EQ("bodies (tree)", body_jntadr, r->nbody, 1, mjOBJ_BODY);
  ARMKIN_EQ("bodies (tree)", body_dofnum, r->nbody, 1, mjOBJ_BODY);
  ARMKIN_EQ("bodies (tree)", body_dofadr, r->nbody, 1, mjOBJ_BODY);
  ARMKIN_NEAR("body_pos/quat", body_pos, r->nbody, 3, mjOBJ_BODY);
  ARMKIN_NEAR("body_pos/quat", body_quat, r->nbody, 4, mjOBJ_BODY);

  // bodies: inertials (camera_mount's come from a mesh in the reference)
  ARMKIN_NEAR("body_mass", body_mass, r->nbody, 1, mjOBJ_BODY);
  ARMKIN_NEAR("body_ipos", body_ipos, r->nbody, 3, mjOBJ_BODY);
  // The inertia tensor in the body frame, R diag(inertia) R^T: MuJoCo versions order a mesh's
  // principal axes differently (4.2 gives camera_mount's iquat with its axes permuted), the
  // tensor is what the physics reads.
  {
    double maxdiff = 0;
    for (int b = 0; b < r->nbody; ++b) {
      const auto tensor = [b](const mjModel* m) {
        mjtNum R[9], I[9];
        mju_quat2Mat(R, m->body_iquat + 4 * b);
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            I[3 * i + j] = 0;
            for (int k = 0; k < 3; ++k) I[3 * i + j] += R[3 * i + k] * m->body_inertia[3 * b + k] * R[3 * j + k];
          }
        return std::vector<double>(I, I + 9);
      };
      const auto ie = tensor(e), ir = tensor(r);
      for (int i = 0; i < 9; ++i) {
        EXPECT_NEAR(ie[i], ir[i], 1e-12) << "inertia tensor [" << i << "] of body " << b;
        maxdiff = std::max(maxdiff, std::abs(ie[i] - ir[i]));
      }
    }
    log.Note("body inertia tensor", maxdiff);
  }
  ARMKIN_EQ("body_ipos", body_sameframe, r->nbody, 1, mjOBJ_BODY);

  // joints and dofs
  ExpectNamesEq("joint", e, r, mjOBJ_JOINT, r->njnt);
  ARMKIN_EQ("joints", jnt_type, r->njnt, 1, mjOBJ_JOINT);
  ARMKIN_EQ("joints", jnt_bodyid, r->njnt, 1, mjOBJ_JOINT);
  ARMKIN_EQ("joints", jnt_qposadr, r->njnt, 1, mjOBJ_JOINT);
  ARMKIN_EQ("joints", jnt_dofadr, r->njnt, 1, mjOBJ_JOINT);
  ARMKIN_EQ("joints", jnt_limited, r->njnt, 1, mjOBJ_JOINT);
  ARMKIN_NEAR("joints", jnt_axis, r->njnt, 3, mjOBJ_JOINT);
  ARMKIN_NEAR("joints", jnt_pos, r->njnt, 3, mjOBJ_JOINT);
  ARMKIN_NEAR("joints", jnt_range, r->njnt, 2, mjOBJ_JOINT);
  ARMKIN_NEAR("joints", jnt_stiffness, r->njnt, 1, mjOBJ_JOINT);
  ARMKIN_NEAR("joints", jnt_margin, r->njnt, 1, mjOBJ_JOINT);
  ARMKIN_NEAR("joints", jnt_solref, r->njnt, mjNREF, mjOBJ_JOINT);
  ARMKIN_NEAR("joints", jnt_solimp, r->njnt, mjNIMP, mjOBJ_JOINT);
  ARMKIN_NEAR("qpos0", qpos0, r->nq, 1, mjOBJ_UNKNOWN);
  ARMKIN_NEAR("qpos0", qpos_spring, r->nq, 1, mjOBJ_UNKNOWN);
  ARMKIN_EQ("dofs", dof_bodyid, r->nv, 1, mjOBJ_UNKNOWN);
  ARMKIN_EQ("dofs", dof_jntid, r->nv, 1, mjOBJ_UNKNOWN);
  ARMKIN_EQ("dofs", dof_parentid, r->nv, 1, mjOBJ_UNKNOWN);
  ARMKIN_NEAR("dofs", dof_damping, r->nv, 1, mjOBJ_UNKNOWN);
  ARMKIN_NEAR("dofs", dof_frictionloss, r->nv, 1, mjOBJ_UNKNOWN);
  ARMKIN_NEAR("dofs", dof_armature, r->nv, 1, mjOBJ_UNKNOWN);
  ARMKIN_NEAR("dofs", dof_solref, r->nv, mjNREF, mjOBJ_UNKNOWN);
  ARMKIN_NEAR("dofs", dof_solimp, r->nv, mjNIMP, mjOBJ_UNKNOWN);

  // sites
  ExpectNamesEq("site", e, r, mjOBJ_SITE, r->nsite);
  ARMKIN_EQ("sites", site_bodyid, r->nsite, 1, mjOBJ_SITE);
  ARMKIN_NEAR("sites", site_pos, r->nsite, 3, mjOBJ_SITE);
  ARMKIN_NEAR("sites", site_quat, r->nsite, 4, mjOBJ_SITE);

  // actuators
  ExpectNamesEq("actuator", e, r, mjOBJ_ACTUATOR, r->nu);
  ARMKIN_EQ("actuators", actuator_trntype, r->nu, 1, mjOBJ_ACTUATOR);
  ARMKIN_EQ("actuators", actuator_trnid, r->nu, 2, mjOBJ_ACTUATOR);
  ARMKIN_EQ("actuators", actuator_dyntype, r->nu, 1, mjOBJ_ACTUATOR);
  ARMKIN_EQ("actuators", actuator_gaintype, r->nu, 1, mjOBJ_ACTUATOR);
  ARMKIN_EQ("actuators", actuator_biastype, r->nu, 1, mjOBJ_ACTUATOR);
  ARMKIN_EQ("actuators", actuator_forcelimited, r->nu, 1, mjOBJ_ACTUATOR);
  ARMKIN_EQ("actuators", actuator_ctrllimited, r->nu, 1, mjOBJ_ACTUATOR);
  ARMKIN_EQ("actuators", actuator_actlimited, r->nu, 1, mjOBJ_ACTUATOR);
  ARMKIN_NEAR("actuators", actuator_dynprm, r->nu, mjNDYN, mjOBJ_ACTUATOR);
  ARMKIN_NEAR("actuators", actuator_gainprm, r->nu, mjNGAIN, mjOBJ_ACTUATOR);
  ARMKIN_NEAR("actuators", actuator_biasprm, r->nu, mjNBIAS, mjOBJ_ACTUATOR);
  ARMKIN_NEAR("actuators", actuator_forcerange, r->nu, 2, mjOBJ_ACTUATOR);
  ARMKIN_NEAR("actuators", actuator_ctrlrange, r->nu, 2, mjOBJ_ACTUATOR);
  ARMKIN_NEAR("actuators", actuator_gear, r->nu, 6, mjOBJ_ACTUATOR);

  // options
  const mjOption& oe = e->opt;
  const mjOption& orf = r->opt;
  auto opt_near = [&](const char* field, const mjtNum* a, const mjtNum* b, int n) {
    ExpectArrayNear(field, a, b, 1, n, r, mjOBJ_UNKNOWN, log, "opt");
  };
  auto opt_eq = [&](const char* field, int a, int b) {
    EXPECT_EQ(a, b) << "opt." << field;
    log.Note("opt", a == b ? 0.0 : 1.0);
  };
  opt_near("opt.timestep", &oe.timestep, &orf.timestep, 1);
  opt_near("opt.impratio", &oe.impratio, &orf.impratio, 1);
  opt_near("opt.tolerance", &oe.tolerance, &orf.tolerance, 1);
  opt_near("opt.noslip_tolerance", &oe.noslip_tolerance, &orf.noslip_tolerance, 1);
  opt_near("opt.gravity", oe.gravity, orf.gravity, 3);
  opt_near("opt.wind", oe.wind, orf.wind, 3);
  opt_near("opt.magnetic", oe.magnetic, orf.magnetic, 3);
  opt_near("opt.density", &oe.density, &orf.density, 1);
  opt_near("opt.viscosity", &oe.viscosity, &orf.viscosity, 1);
  opt_near("opt.o_margin", &oe.o_margin, &orf.o_margin, 1);
  opt_near("opt.o_solref", oe.o_solref, orf.o_solref, mjNREF);
  opt_near("opt.o_solimp", oe.o_solimp, orf.o_solimp, mjNIMP);
  opt_eq("integrator", oe.integrator, orf.integrator);
  opt_eq("cone", oe.cone, orf.cone);
  opt_eq("jacobian", oe.jacobian, orf.jacobian);
  opt_eq("solver", oe.solver, orf.solver);
  opt_eq("iterations", oe.iterations, orf.iterations);
  opt_eq("noslip_iterations", oe.noslip_iterations, orf.noslip_iterations);
  opt_eq("disableflags", oe.disableflags, orf.disableflags);
  opt_eq("enableflags", oe.enableflags, orf.enableflags);
#if mjVERSION_HEADER < 300
  opt_near("opt.apirate", &oe.apirate, &orf.apirate, 1);
  opt_near("opt.mpr_tolerance", &oe.mpr_tolerance, &orf.mpr_tolerance, 1);
  opt_eq("collision", oe.collision, orf.collision);
  opt_eq("mpr_iterations", oe.mpr_iterations, orf.mpr_iterations);
#endif

  // primitive collision geoms, matched in order within each body
  const auto geoms_e = CollisionPrimitivesPerBody(e);
  const auto geoms_r = CollisionPrimitivesPerBody(r);
  for (int b = 0; b < r->nbody; ++b) {
    ASSERT_EQ(geoms_e[b].size(), geoms_r[b].size())
        << "number of primitive collision geoms in body " << b << " ("
        << Name(r, mjOBJ_BODY, b) << ")";
    for (size_t k = 0; k < geoms_r[b].size(); ++k) {
      CompareGeom(e, geoms_e[b][k], r, geoms_r[b][k], log);
    }
  }

  log.Print();
}

TEST_F(So101ModelTest, StepsOneSecondAtQpos0) {
  ModelPtr m = Load(kEmbeddedScene);
  ASSERT_TRUE(m);
  DataPtr d(mj_makeData(m.get()));
  ASSERT_TRUE(d);
  // ctrl = 0 holds the servos at qpos0
  const int steps = static_cast<int>(std::lround(1.0 / m->opt.timestep));
  for (int i = 0; i < steps; ++i) {
    mj_step(m.get(), d.get());
  }
  EXPECT_NEAR(d->time, 1.0, 1e-9);
  EXPECT_TRUE(StateIsFinite(m.get(), d.get()));
  ExpectNoDataWarnings(d.get());
  for (int i = 0; i < m->nq; ++i) {
    EXPECT_NEAR(d->qpos[i], m->qpos0[i], 0.01) << "qpos[" << i << "] drifted from qpos0";
  }
}

TEST_F(So101ModelTest, ArmPressedIntoFloorStaysWithinContactBuffers) {
  ModelPtr m = Load(kEmbeddedScene);
  ASSERT_TRUE(m);
  DataPtr d(mj_makeData(m.get()));
  ASSERT_TRUE(d);
  // fold the arm down so that the wrist and gripper are pushed onto the floor
  const std::array<mjtNum, 6> target = {0.0, 1.7, -1.6, 1.6, 0.0, 1.5};
  ASSERT_EQ(m->nu, static_cast<int>(target.size()));
  std::copy(target.begin(), target.end(), d->ctrl);
  int max_contacts = 0;
  const int steps = static_cast<int>(std::lround(3.0 / m->opt.timestep));
  for (int i = 0; i < steps; ++i) {
    mj_step(m.get(), d.get());
    max_contacts = std::max(max_contacts, d->ncon);
  }
  EXPECT_GT(max_contacts, 0) << "the pose should touch the floor";
  EXPECT_TRUE(StateIsFinite(m.get(), d.get()));
  ExpectNoDataWarnings(d.get());
}

class Arm6ModelTest : public MujocoTest {};

TEST_F(Arm6ModelTest, StructureAndStepping) {
  ModelPtr m = Load(kArm6Scene);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->nmesh, 0);
  ASSERT_EQ(m->njnt, 6);
  ASSERT_EQ(m->nu, 6);
  EXPECT_NEAR(m->opt.timestep, 0.002, 1e-12);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, "floor"), 0);
  int z_axes = 0;
  for (int j = 0; j < m->njnt; ++j) {
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE) << "joint " << j;
    EXPECT_TRUE(m->jnt_limited[j]) << "joint " << j;
    EXPECT_LT(m->jnt_range[2 * j], m->jnt_range[2 * j + 1]) << "joint " << j;
    EXPECT_GT(m->body_mass[m->jnt_bodyid[j]], 0) << "joint " << j;
    if (m->jnt_axis[3 * j + 2] == 1) ++z_axes;
    EXPECT_EQ(m->actuator_trnid[2 * j], j) << "actuator " << j;
    EXPECT_TRUE(m->actuator_forcelimited[j]) << "actuator " << j;
  }
  EXPECT_LT(z_axes, 6) << "joint axes should not all be z in their body frames";
  const int tool = mj_name2id(m.get(), mjOBJ_SITE, "tool");
  ASSERT_GE(tool, 0);
  EXPECT_LT(std::abs(m->site_quat[4 * tool]), 1 - 1e-6) << "tool site should be rotated";

  DataPtr d(mj_makeData(m.get()));
  ASSERT_TRUE(d);
  const int steps = static_cast<int>(std::lround(1.0 / m->opt.timestep));
  for (int i = 0; i < steps; ++i) {
    mj_step(m.get(), d.get());
  }
  EXPECT_TRUE(StateIsFinite(m.get(), d.get()));
  ExpectNoDataWarnings(d.get());
  for (int i = 0; i < m->nq; ++i) {
    EXPECT_NEAR(d->qpos[i], m->qpos0[i], 0.02) << "qpos[" << i << "] drifted from qpos0";
  }
}

TEST_F(Arm6ModelTest, ToolJacobianHasFullRankAtGenericPoses) {
  ModelPtr m = Load(kArm6Scene);
  ASSERT_TRUE(m);
  ASSERT_EQ(m->nv, 6);
  DataPtr d(mj_makeData(m.get()));
  ASSERT_TRUE(d);
  const int tool = mj_name2id(m.get(), mjOBJ_SITE, "tool");
  ASSERT_GE(tool, 0);
  const std::array<std::array<mjtNum, 6>, 4> poses = {{
      {0.3, -0.5, 0.8, 0.4, 0.9, -0.6},
      {-1.2, 0.4, -1.0, 1.5, -0.7, 2.0},
      {2.0, 1.0, 0.5, -2.0, 1.2, 0.3},
      {0.0, 0.3, -0.6, 0.0, 0.5, 0.0},
  }};
  for (const auto& q : poses) {
    std::copy(q.begin(), q.end(), d->qpos);
    mj_kinematics(m.get(), d.get());
    mj_comPos(m.get(), d.get());
    std::array<mjtNum, 18> jacp{};
    std::array<mjtNum, 18> jacr{};
    mj_jacSite(m.get(), d.get(), jacp.data(), jacr.data(), tool);
    std::array<double, 36> jac{};
    std::copy(jacp.begin(), jacp.end(), jac.begin());
    std::copy(jacr.begin(), jacr.end(), jac.begin() + 18);
    const double det = Det6(jac);
    EXPECT_GT(std::abs(det), 1e-4) << "tool Jacobian nearly singular at q = (" << q[0] << ", "
                                   << q[1] << ", " << q[2] << ", " << q[3] << ", " << q[4]
                                   << ", " << q[5] << "), det " << det;
  }
}

}  // namespace
