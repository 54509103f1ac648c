// armkin.from_mujoco's C++ half: a KinematicArrays filled from the NumPy arrays of a mujoco.MjModel
// (python/armkin/__init__.py reads them off the object), checked as untrusted input: every field is
// a user-writable array, so sizes, indices, name addresses and numbers are checked before
// extract_chain reads them.
#include <cmath>
#include <cstring>
#include <sstream>

#include <utility>

#include "armkin/error.hpp"
#include "armkin/mujoco/version.hpp"
#include "common.hpp"

namespace armkin::py_bind {
namespace {

std::string index_text(long index, long per_row) {
  std::ostringstream s;
  s << "[";
  if (per_row > 1)
    s << index / per_row << ", " << index % per_row;
  else
    s << index;
  s << "]";
  return s.str();
}

py::handle field(const py::dict& arrays, const char* name) {
  if (!arrays.contains(name)) throw ArgumentError(std::string("model arrays: no field ") + name);
  return arrays[name];
}

template <class T>
std::vector<T> read(const py::dict& arrays, const char* name, long long count, int per_row) {
  const py::handle h = field(arrays, name);
  py::array a = py::array::ensure(h);
  if (!a) throw ModelError(std::string("model.") + name + " is not an array of numbers");
  const char kind = a.dtype().kind();
  const bool integral = kind == 'i' || kind == 'u' || kind == 'b';
  if (std::is_integral_v<T> ? !integral : !(integral || kind == 'f'))
    throw ModelError(std::string("model.") + name + " has dtype " + py::str(a.dtype()).cast<std::string>() + "; expected " +
                     (std::is_integral_v<T> ? "integers" : "real numbers"));
  if (a.size() != count * per_row)
    throw ModelError(std::string("model.") + name + " has " + std::to_string(a.size()) + " entries, expected " +
                     std::to_string(count * per_row));
  const auto c = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!c) throw py::error_already_set();
  std::vector<T> out(c.data(), c.data() + c.size());
  if constexpr (std::is_floating_point_v<T>) {
    for (size_t i = 0; i < out.size(); ++i)
      if (!std::isfinite(out[i])) {
        std::ostringstream s;
        s << "model." << name << index_text(static_cast<long>(i), per_row) << " is " << out[i]
          << "; the model's numbers must be finite";
        throw ModelError(s.str());
      }
  }
  return out;
}

// Every entry of v (count x per_row) in [lo, hi).
void check_range(const std::vector<int>& v, const char* name, int per_row, int lo, int hi, const char* what) {
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i] < lo || v[i] >= hi)
      throw ModelError(std::string("model.") + name + index_text(static_cast<long>(i), per_row) + " is " +
                       std::to_string(v[i]) + ", not " + what + " (" + std::to_string(lo) + " to " + std::to_string(hi - 1) + ")");
}

std::vector<std::string> read_names(const std::string& names, const py::dict& arrays, const char* adr_field, int count) {
  const std::vector<int> adr = read<int>(arrays, adr_field, count, 1);
  std::vector<std::string> out;
  out.reserve(adr.size());
  for (size_t i = 0; i < adr.size(); ++i) {
    if (adr[i] < 0 || static_cast<size_t>(adr[i]) >= names.size())
      throw ModelError(std::string("model.") + adr_field + "[" + std::to_string(i) + "] is " + std::to_string(adr[i]) +
                       ", outside model.names (" + std::to_string(names.size()) + " bytes)");
    const size_t end = names.find('\0', static_cast<size_t>(adr[i]));
    if (end == std::string::npos) throw ModelError(std::string("model.") + adr_field + "[" + std::to_string(i) + "]: the name has no end");
    out.push_back(names.substr(static_cast<size_t>(adr[i]), end - static_cast<size_t>(adr[i])));
  }
  return out;
}

}  // namespace

std::vector<std::string> kinematic_field_names() {
  std::vector<std::string> out;
#define ARMKIN_FIELD_NAME(type, name, count, per_row) out.push_back(#name);
  ARMKIN_KINEMATIC_FIELDS(ARMKIN_FIELD_NAME)
  ARMKIN_INERTIAL_FIELDS(ARMKIN_FIELD_NAME)
#undef ARMKIN_FIELD_NAME
#define ARMKIN_NAME_ADR(name, count, adr) out.push_back(#adr);
  ARMKIN_KINEMATIC_NAMES(ARMKIN_NAME_ADR)
#undef ARMKIN_NAME_ADR
  for (const char* name : {"body_sameframe", "site_sameframe", "geom_sameframe"}) out.push_back(name);
  return out;
}

KinematicArrays kinematic_arrays_from(const py::dict& sizes, const py::dict& arrays, const py::bytes& names_bytes) {
  KinematicArrays k;
  const auto size = [&](const char* name) {
    if (!sizes.contains(name)) throw ArgumentError(std::string("model sizes: no ") + name);
    const long long v = sizes[name].cast<long long>();
    if (v < 0 || v > (1LL << 30)) throw ModelError(std::string("model.") + name + " is " + std::to_string(v) + ", not a size");
    return static_cast<int>(v);
  };
  k.nq = size("nq");
  k.nv = size("nv");
  k.nbody = size("nbody");
  k.njnt = size("njnt");
  k.nsite = size("nsite");
  k.ngeom = size("ngeom");
  // The MuJoCo of this process is the one that compiled the model (one libmujoco: armkin links
  // the mujoco package's), so its quaternion arithmetic is the model's (version.hpp).
  k.mujoco_arithmetic = mj::mujoco_arithmetic(mj::linked_version());
#define ARMKIN_READ_FIELD(type, name, count, per_row) k.name = read<type>(arrays, #name, k.count, per_row);
  ARMKIN_KINEMATIC_FIELDS(ARMKIN_READ_FIELD)
  ARMKIN_INERTIAL_FIELDS(ARMKIN_READ_FIELD)
#undef ARMKIN_READ_FIELD
  // opt.gravity, zero where the model disables it (python/armkin/__init__.py reads the flag).
  const std::vector<double> gravity = read<double>(arrays, "gravity", 1, 3);
  for (int i = 0; i < 3; ++i) k.gravity[i] = gravity[i];
  const std::string names = names_bytes;
#define ARMKIN_READ_NAMES(name, count, adr) k.name = read_names(names, arrays, #adr, k.count);
  ARMKIN_KINEMATIC_NAMES(ARMKIN_READ_NAMES)
#undef ARMKIN_READ_NAMES

  // Indices, as MuJoCo's compiler leaves them: parents before children (so the walk to the world
  // ends), joint, site and geom bodies and addresses inside their arrays.
  if (k.nbody < 1) throw ModelError("model.nbody is 0; a compiled model has at least the world body");
  check_range(k.body_parentid, "body_parentid", 1, 0, k.nbody, "a body");
  if (k.body_parentid[0] != 0) throw ModelError("model.body_parentid[0] is not 0 (the world is its own parent)");
  for (int b = 1; b < k.nbody; ++b)
    if (k.body_parentid[b] >= b)
      throw ModelError("model.body_parentid[" + std::to_string(b) + "] is " + std::to_string(k.body_parentid[b]) +
                       ", not a body before it");
  check_range(k.body_jntnum, "body_jntnum", 1, 0, k.njnt + 1, "a joint count");
  for (int b = 0; b < k.nbody; ++b) {
    const int adr = k.body_jntadr[b], num = k.body_jntnum[b];
    if (num == 0 ? adr < -1 || adr >= std::max(k.njnt, 1) : adr < 0 || adr + num > k.njnt)
      throw ModelError("model.body_jntadr[" + std::to_string(b) + "] is " + std::to_string(adr) + " with " +
                       std::to_string(num) + " joints, outside the " + std::to_string(k.njnt) + " joints");
  }
  check_range(k.jnt_bodyid, "jnt_bodyid", 1, 0, k.nbody, "a body");
  check_range(k.jnt_qposadr, "jnt_qposadr", 1, 0, std::max(k.nq, 1), "a qpos address");
  check_range(k.jnt_dofadr, "jnt_dofadr", 1, 0, std::max(k.nv, 1), "a dof address");
  check_range(k.site_bodyid, "site_bodyid", 1, 0, k.nbody, "a body");
  check_range(k.geom_bodyid, "geom_bodyid", 1, 0, k.nbody, "a body");
  for (int j = 0; j < k.njnt; ++j) {
    // A free joint takes 7 qpos entries and a ball 4; all of them inside qpos.
    const int type = k.jnt_type[j];
    const int width = type == 0 ? 7 : type == 1 ? 4 : 1;
    if (type < 0 || type > 3) throw ModelError("model.jnt_type[" + std::to_string(j) + "] is " + std::to_string(type) + ", not a joint type (0 to 3)");
    if (k.jnt_qposadr[j] + width > k.nq)
      throw ModelError("model.jnt_qposadr[" + std::to_string(j) + "] is " + std::to_string(k.jnt_qposadr[j]) +
                       ", past the end of qpos (" + std::to_string(k.nq) + ")");
  }
  // Where mj_kinematics copies the body's or inertial frame, the offsets it applies (chain.hpp).
  SameFrameArrays same;
  same.body_sameframe = read<int>(arrays, "body_sameframe", k.nbody, 1);
  same.site_sameframe = read<int>(arrays, "site_sameframe", k.nsite, 1);
  same.geom_sameframe = read<int>(arrays, "geom_sameframe", k.ngeom, 1);
  same.body_ipos = k.body_ipos;
  same.body_iquat = k.body_iquat;
  for (const auto& [v, name] : {std::pair{&same.body_sameframe, "body_sameframe"}, std::pair{&same.site_sameframe, "site_sameframe"},
                                 std::pair{&same.geom_sameframe, "geom_sameframe"}})
    check_range(*v, name, 1, 0, 5, "a frame code (mjtSameFrame)");
  try {
    resolve_sameframe(k, same, "model");
  } catch (const InputError& e) {
    throw ModelError(e.what());
  }
  return k;
}

}  // namespace armkin::py_bind
