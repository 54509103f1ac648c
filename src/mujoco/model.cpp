// Loading MJCF, copying the kinematic arrays out of mjModel, and MuJoCo's reference answers.
#include <mujoco/mujoco.h>

#include <cstring>
#include <filesystem>
#include <system_error>

#include "armkin/error.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/model_file.hpp"

namespace armkin::mj {

void ModelDeleter::operator()(mjModel_* m) const { mj_deleteModel(m); }
void DataDeleter::operator()(mjData_* d) const { mj_deleteData(d); }

std::string version() {
  // mj_version() is 222 for 2.2.2 and 338 for 3.3.8.
  const int v = mj_version();
  return std::to_string(v / 100) + "." + std::to_string(v / 10 % 10) + "." + std::to_string(v % 10);
}

std::string default_model_path() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::vector<fs::path> candidates;
  if (!ec) candidates.push_back(exe.parent_path().parent_path() / "share/armkin/models/so101/scene.xml");
  candidates.push_back(fs::path(ARMKIN_SOURCE_MODEL_DIR) / "so101/scene.xml");
  for (const auto& p : candidates)
    if (fs::is_regular_file(p, ec)) return p.string();
  throw InputError("the embedded SO-101 model was not found (looked in " + candidates.front().string() + " and " +
                   candidates.back().string() + "); pass --model PATH");
}

ModelPtr load_model(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError("model file '" + path + "' not found");
  if (!fs::is_regular_file(path, ec)) throw InputError("model path '" + path + "' is not a file");
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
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
template <class T>
std::vector<T> copy(const T* a, int n) {
  return std::vector<T>(a, a + n);
}
std::vector<int> copy_bytes(const mjtByte* a, int n) { return std::vector<int>(a, a + n); }
}  // namespace

KinematicArrays kinematic_arrays(const mjModel_* m) {
  KinematicArrays k;
  k.nq = m->nq;
  k.nv = m->nv;
  k.nbody = m->nbody;
  k.njnt = m->njnt;
  k.nsite = m->nsite;
  k.body_names = names(m, m->name_bodyadr, m->nbody);
  k.jnt_names = names(m, m->name_jntadr, m->njnt);
  k.site_names = names(m, m->name_siteadr, m->nsite);
  k.body_parentid = copy(m->body_parentid, m->nbody);
  k.body_jntadr = copy(m->body_jntadr, m->nbody);
  k.body_jntnum = copy(m->body_jntnum, m->nbody);
  k.body_pos = copy(m->body_pos, 3 * m->nbody);
  k.body_quat = copy(m->body_quat, 4 * m->nbody);
  k.jnt_type = copy(m->jnt_type, m->njnt);
  k.jnt_bodyid = copy(m->jnt_bodyid, m->njnt);
  k.jnt_qposadr = copy(m->jnt_qposadr, m->njnt);
  k.jnt_dofadr = copy(m->jnt_dofadr, m->njnt);
  k.jnt_limited = copy_bytes(m->jnt_limited, m->njnt);
  k.jnt_axis = copy(m->jnt_axis, 3 * m->njnt);
  k.jnt_pos = copy(m->jnt_pos, 3 * m->njnt);
  k.jnt_range = copy(m->jnt_range, 2 * m->njnt);
  k.qpos0 = copy(m->qpos0, m->nq);
  k.site_bodyid = copy(m->site_bodyid, m->nsite);
  k.site_pos = copy(m->site_pos, 3 * m->nsite);
  k.site_quat = copy(m->site_quat, 4 * m->nsite);
  return k;
}

void reference(const mjModel_* m, mjData_* d, const Chain& chain, const double* q, bool jacobians,
               ReferencePose& out) {
  mju_copy(d->qpos, m->qpos0, m->nq);
  for (int c = 0; c < chain.dof(); ++c) d->qpos[chain.joints()[chain.coord_joint()[c]].qposadr] = q[c];
  mj_kinematics(m, d);
  const int nb = static_cast<int>(chain.bodies().size());
  out.p_WB.resize(nb);
  out.R_WB.resize(nb);
  for (int b = 0; b < nb; ++b) {
    const int id = chain.bodies()[b].mj_id;
    std::memcpy(out.p_WB[b].data(), d->xpos + 3 * id, sizeof(Vec3));
    std::memcpy(out.R_WB[b].data(), d->xmat + 9 * id, sizeof(Mat3));
  }
  const int nj = static_cast<int>(chain.joints().size());
  out.anchor_W.resize(nj);
  out.axis_W.resize(nj);
  for (int j = 0; j < nj; ++j) {
    const int id = chain.joints()[j].mj_id;
    std::memcpy(out.anchor_W[j].data(), d->xanchor + 3 * id, sizeof(Vec3));
    std::memcpy(out.axis_W[j].data(), d->xaxis + 3 * id, sizeof(Vec3));
  }
  const bool site = chain.end().kind == EndKind::kSite;
  const int id = chain.end().mj_id;
  std::memcpy(out.p_WE.data(), (site ? d->site_xpos : d->xpos) + 3 * id, sizeof(Vec3));
  std::memcpy(out.R_WE.data(), (site ? d->site_xmat : d->xmat) + 9 * id, sizeof(Mat3));
  if (!jacobians) return;

  mj_comPos(m, d);  // mj_jac reads cdof and subtree_com, which only mj_comPos computes
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
  if (site)
    mj_jacSite(m, d, jacp.data(), jacr.data(), id);
  else
    mj_jacBody(m, d, jacp.data(), jacr.data(), id);
  const int n = chain.dof();
  out.jacp.resize(3 * n);
  out.jacr.resize(3 * n);
  for (int c = 0; c < n; ++c) {
    const int dof = chain.joints()[chain.coord_joint()[c]].dofadr;
    for (int r = 0; r < 3; ++r) {
      out.jacp[r * n + c] = jacp[r * m->nv + dof];
      out.jacr[r * n + c] = jacr[r * m->nv + dof];
    }
  }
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
