// Loading MJCF, copying the kinematic arrays out of mjModel, and MuJoCo's reference answers.
#include <mujoco/mujoco.h>

#include <cstring>
#include <filesystem>
#include <mutex>
#include <system_error>

#include "armkin/error.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "load_xml.hpp"
#include "armkin/mujoco/version.hpp"

namespace armkin::mj {

void ModelDeleter::operator()(mjModel_* m) const { mj_deleteModel(m); }
void DataDeleter::operator()(mjData_* d) const { mj_deleteData(d); }

// Found relative to the running program, never through a path compiled in: the first
// share/armkin/models/so101/scene.xml beside one of the program's ancestor directories. The
// installed tool, <prefix>/bin/armkin, reads <prefix>/share/armkin/models (a wheel: armkin/bin
// and armkin/share/armkin); the build tree mirrors that layout (build/share/armkin/models links
// the source tree's models/) for build/bin, build/tests and build-fuzz/tests/fuzz alike. Other
// programs give the model file.
std::string default_model_path() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("the embedded SO-101 model is found beside the program, which is unknown here; give a model file");
  const fs::path rel = "share/armkin/models/so101/scene.xml";
  for (fs::path d = exe.parent_path().parent_path();; d = d.parent_path()) {
    const fs::path p = d / rel;
    if (fs::is_regular_file(p, ec)) {
      // The build tree's link resolved: the path printed is the model's own.
      const fs::path real = fs::canonical(p, ec);
      return ec ? p.string() : real.string();
    }
    if (d == d.parent_path()) break;
  }
  throw InputError("the embedded SO-101 model was not found (looked for " + rel.string() + " above " +
                   exe.parent_path().string() + "); give a model file");
}

mjModel* load_xml(const char* path, char* error, int error_size) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  return mj_loadXML(path, nullptr, error, error_size);
}

ModelPtr load_model(const std::string& path) {
  check_linked_version();  // a library user's start-up: one MuJoCo's headers, another's library
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError("model file '" + path + "' not found");
  if (!fs::is_regular_file(path, ec)) throw InputError("model path '" + path + "' is not a file");
  char error[1000] = "";
  mjModel* m = load_xml(path.c_str(), error, sizeof(error));
  if (!m) {
    std::string msg = error;
    for (char& c : msg)
      if (c == '\n' || c == '\r') c = ' ';
    throw InputError("MuJoCo rejected model '" + path + "': " + msg);
  }
  return ModelPtr(m);
}

DataPtr make_data(const mjModel_* m) { return DataPtr(mj_makeData(m)); }

namespace {
std::vector<std::string> names(const mjModel* m, const int* adr, int n) {
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) out.emplace_back(m->names + adr[i]);
  return out;
}
// A copy converted to T (jnt_limited is mjtByte in mjModel, int in KinematicArrays).
template <class T, class S>
std::vector<T> copy_as(const S* a, long long n) {
  return std::vector<T>(a, a + n);
}
}  // namespace

KinematicArrays kinematic_arrays(const mjModel_* m) {
  KinematicArrays k;
  k.nq = m->nq;
  k.nv = m->nv;
  k.nbody = m->nbody;
  k.njnt = m->njnt;
  k.nsite = m->nsite;
  k.ngeom = m->ngeom;
  k.mujoco_arithmetic = mujoco_arithmetic(mj_version());
#define ARMKIN_COPY_NAMES(name, count, adr) k.name = names(m, m->adr, m->count);
  ARMKIN_KINEMATIC_NAMES(ARMKIN_COPY_NAMES)
#undef ARMKIN_COPY_NAMES
#define ARMKIN_COPY_FIELD(type, name, count, per_row) k.name = copy_as<type>(m->name, 1LL * per_row * m->count);
  ARMKIN_KINEMATIC_FIELDS(ARMKIN_COPY_FIELD)
  ARMKIN_INERTIAL_FIELDS(ARMKIN_COPY_FIELD)
#undef ARMKIN_COPY_FIELD
  for (int i = 0; i < 3; ++i) k.gravity[i] = (m->opt.disableflags & mjDSBL_GRAVITY) ? 0.0 : m->opt.gravity[i];
  SameFrameArrays same;
  same.body_sameframe = copy_as<int>(m->body_sameframe, m->nbody);
  same.site_sameframe = copy_as<int>(m->site_sameframe, m->nsite);
  same.geom_sameframe = copy_as<int>(m->geom_sameframe, m->ngeom);
  same.body_ipos = copy_as<double>(m->body_ipos, 3LL * m->nbody);
  same.body_iquat = copy_as<double>(m->body_iquat, 4LL * m->nbody);
  resolve_sameframe(k, same, "model arrays");
  return k;
}

namespace {
// out[i] = the row of src (one Vec3 or Mat3 per MuJoCo object) of items[i].mj_id.
template <class Item, class Row>
void gather_rows(const std::vector<Item>& items, const double* src, std::vector<Row>& out) {
  out.resize(items.size());
  for (size_t i = 0; i < items.size(); ++i)
    std::memcpy(out[i].data(), src + out[i].size() * items[i].mj_id, sizeof(Row));
}
}  // namespace

void gather_reference(const Chain& chain, const WorldArrays& w, ReferencePose& out) {
  gather_rows(chain.bodies(), w.xpos, out.p_WB);
  gather_rows(chain.bodies(), w.xmat, out.R_WB);
  gather_rows(chain.joints(), w.xanchor, out.anchor_W);
  gather_rows(chain.joints(), w.xaxis, out.axis_W);
  std::memcpy(out.p_WE.data(), w.p_WE, sizeof(Vec3));
  std::memcpy(out.R_WE.data(), w.R_WE, sizeof(Mat3));
  if (!w.jacp) return;
  const int n = chain.dof();
  out.jacp.resize(3 * n);
  out.jacr.resize(3 * n);
  for (int c = 0; c < n; ++c) {
    const int dof = chain.joints()[chain.coord_joint()[c]].dofadr;
    for (int r = 0; r < 3; ++r) {
      out.jacp[r * n + c] = w.jacp[r * w.nv + dof];
      out.jacr[r * n + c] = w.jacr[r * w.nv + dof];
    }
  }
}

void reference(const mjModel_* m, mjData_* d, const Chain& chain, const double* q, bool jacobians,
               ReferencePose& out) {
  chain_to_qpos(chain, m->qpos0, m->nq, q, d->qpos);
  mj_kinematics(m, d);
  const bool site = chain.end().kind == EndKind::kSite;
  const int id = chain.end().mj_id;
  WorldArrays w;
  w.xpos = d->xpos;
  w.xmat = d->xmat;
  w.xanchor = d->xanchor;
  w.xaxis = d->xaxis;
  w.p_WE = (site ? d->site_xpos : d->xpos) + 3 * id;
  w.R_WE = (site ? d->site_xmat : d->xmat) + 9 * id;
  std::vector<mjtNum> jacp, jacr;
  if (jacobians) {
    mj_comPos(m, d);  // mj_jac reads cdof and subtree_com, which only mj_comPos computes
    jacp.resize(3 * m->nv);
    jacr.resize(3 * m->nv);
    if (site)
      mj_jacSite(m, d, jacp.data(), jacr.data(), id);
    else
      mj_jacBody(m, d, jacp.data(), jacr.data(), id);
    w.jacp = jacp.data();
    w.jacr = jacr.data();
    w.nv = m->nv;
  }
  gather_reference(chain, w, out);
}

void reference_rne(const mjModel_* m, mjData_* d, const Chain& chain, const double* q, const double* qd,
                   const double* qdd, double* tau) {
  chain_to_qpos(chain, m->qpos0, m->nq, q, d->qpos);
  mju_zero(d->qvel, m->nv);
  mju_zero(d->qacc, m->nv);
  for (int c = 0; c < chain.dof(); ++c) {
    const int dof = chain.joints()[chain.coord_joint()[c]].dofadr;
    if (qd) d->qvel[dof] = qd[c];
    if (qdd) d->qacc[dof] = qdd[c];
  }
  // mj_rne reads cinert and cdof (mj_comPos) and cvel and cdof_dot (mj_comVel).
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_comVel(m, d);
  // qfrc_inverse as the scratch result: no allocation, so the bench can time this call.
  mj_rne(m, d, qdd ? 1 : 0, d->qfrc_inverse);
  for (int c = 0; c < chain.dof(); ++c) tau[c] = d->qfrc_inverse[chain.joints()[chain.coord_joint()[c]].dofadr];
}

std::vector<unsigned char> arm_geoms(const mjModel_* m, const Chain& chain) {
  return arm_geom_mask(chain, m->nbody, m->body_parentid, m->ngeom, m->geom_bodyid, m->geom_type);
}

int warning_count(const mjData_* d, std::string* first) {
  int total = 0;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > 0 && first && first->empty())
      *first = mju_warningText(i, d->warning[i].lastinfo);
    total += d->warning[i].number;
  }
  return total;
}

}  // namespace armkin::mj

namespace armkin::mj {

Arm load_arm(const std::string& model_path, const ChainSpec& spec) { return load_arm(model_path, spec, {}); }

}  // namespace armkin::mj
