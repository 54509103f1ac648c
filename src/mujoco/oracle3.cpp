// The MuJoCo 3 oracle: spawn Node on oracle/mujoco3/oracle.mjs, talk JSON over pipes.
// This file does not include <mujoco/mujoco.h>: MuJoCo 3 lives in the Node process.
#include "armkin/mujoco/oracle3.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <system_error>
#include <type_traits>

#include "armkin/error.hpp"

extern char** environ;

namespace armkin::oracle3 {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A model compile takes ~3 s; this only stops a wedged child from hanging armkin forever.
constexpr auto kTimeout = std::chrono::minutes(10);

bool is_executable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// Owns a file descriptor.
struct Fd {
  int fd = -1;
  Fd() = default;
  explicit Fd(int f) : fd(f) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  Fd(Fd&& o) noexcept : fd(o.fd) { o.fd = -1; }
  ~Fd() { reset(); }
  void reset() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
};

struct Pipe {
  Fd read, write;
};

Pipe make_pipe() {
  int p[2];
  if (::pipe2(p, O_CLOEXEC) != 0) throw std::system_error(errno, std::generic_category(), "pipe2");
  Pipe out;
  out.read.fd = p[0];
  out.write.fd = p[1];
  return out;
}

// SIGPIPE would kill armkin if the child exits before reading its whole request: block it on
// this thread while writing, then drop any pending one, so that write() just fails with EPIPE.
class SigpipeGuard {
 public:
  SigpipeGuard() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    sigpending(&pending_before_);
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeGuard() {
    if (!sigismember(&pending_before_, SIGPIPE)) {
      const timespec zero{0, 0};
      while (sigtimedwait(&pipe_, nullptr, &zero) > 0) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeGuard(const SigpipeGuard&) = delete;
  SigpipeGuard& operator=(const SigpipeGuard&) = delete;

 private:
  sigset_t pipe_, old_, pending_before_;
};

struct ChildOutput {
  int status = 0;  // waitpid status
  bool timed_out = false;
  std::string out, err;
};

// Runs argv with `input` on its stdin and collects stdout and stderr. Writing and reading are
// interleaved with poll(), so neither side can block the other whatever the sizes.
ChildOutput run_child(const std::vector<std::string>& argv, const std::string& input) {
  Pipe in = make_pipe(), out = make_pipe(), err = make_pipe();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in.read.fd, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out.write.fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err.write.fd, STDERR_FILENO);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw InputError("cannot start '" + argv[0] + "': " + std::strerror(rc));
  in.read.reset();
  out.write.reset();
  err.write.reset();
  ::fcntl(in.write.fd, F_SETFL, O_NONBLOCK);

  SigpipeGuard guard;
  ChildOutput r;
  size_t written = 0;
  if (input.empty()) in.write.reset();
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  char buf[1 << 16];
  while (out.read.fd >= 0 || err.read.fd >= 0) {
    pollfd fds[3];
    int n = 0;
    Fd* owners[3];
    for (Fd* f : {&in.write, &out.read, &err.read}) {
      if (f->fd < 0) continue;
      fds[n] = {f->fd, static_cast<short>(f == &in.write ? POLLOUT : POLLIN), 0};
      owners[n++] = f;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      r.timed_out = true;
      ::kill(pid, SIGKILL);
      break;
    }
    const int ready = ::poll(fds, n, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno != EINTR) break;
    for (int i = 0; i < n && ready > 0; ++i) {
      if (fds[i].revents == 0) continue;
      Fd* f = owners[i];
      if (f == &in.write) {
        const ssize_t w = ::write(f->fd, input.data() + written, input.size() - written);
        if (w > 0) written += static_cast<size_t>(w);
        if ((w < 0 && errno != EAGAIN && errno != EINTR) || written == input.size()) f->reset();
      } else {
        const ssize_t got = ::read(f->fd, buf, sizeof(buf));
        if (got > 0)
          (f == &out.read ? r.out : r.err).append(buf, static_cast<size_t>(got));
        else if (got == 0 || (errno != EAGAIN && errno != EINTR))
          f->reset();
      }
    }
  }
  in.write.reset();
  while (::waitpid(pid, &r.status, 0) < 0 && errno == EINTR) {
  }
  return r;
}

// The one line of the child's stderr that says what went wrong: the oracle's "error: ..." line,
// else the first line naming an error (Node's own failures print a stack), else the first line.
std::string error_line(const std::string& err) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < err.size()) {
    size_t end = err.find('\n', start);
    if (end == std::string::npos) end = err.size();
    std::string line = one_line(err.substr(start, end - start));
    if (!line.empty()) lines.push_back(line);
    start = end + 1;
  }
  for (const auto& l : lines)
    if (l.rfind("error: ", 0) == 0) return l.substr(7);
  for (const auto& l : lines)
    if (l.find("Error") != std::string::npos) return l;
  return lines.empty() ? "" : lines.front();
}

json call(const json& request) {
  const std::string node = node_executable();
  const std::string script = oracle_script();
  const ChildOutput r = run_child({node, script}, request.dump());
  const std::string what = "MuJoCo 3 oracle (" + node + " " + script + ")";
  if (r.timed_out) throw InputError(what + " did not answer within 10 minutes and was stopped");
  if (WIFSIGNALED(r.status))
    throw InputError(what + " died from signal " + std::to_string(WTERMSIG(r.status)) + " (" +
                     strsignal(WTERMSIG(r.status)) + ")");
  const int code = WIFEXITED(r.status) ? WEXITSTATUS(r.status) : -1;
  if (code != 0) {
    const std::string line = error_line(r.err);
    if (line.find("ERR_MODULE_NOT_FOUND") != std::string::npos || line.find("Cannot find package") != std::string::npos)
      throw InputError("mujoco-js is not installed for " + script + "; run `npm ci` in oracle/mujoco3 (" + line + ")");
    if (code == 2 && !line.empty()) throw InputError("MuJoCo 3 oracle: " + line);
    throw InputError(what + " failed with exit code " + std::to_string(code) +
                     (line.empty() ? " and no message" : ": " + line));
  }
  try {
    return json::parse(r.out);
  } catch (const json::exception&) {
    throw InputError(what + " exited normally but its output is not one JSON object (" +
                     std::to_string(r.out.size()) + " bytes)");
  }
}

template <class T>
std::vector<T> get_vec(const json& j, const char* key) {
  return j.at(key).get<std::vector<T>>();
}

// Numbers JSON.stringify wrote as null are NaN or infinite.
std::vector<double> doubles(const json& a) {
  std::vector<double> v;
  v.reserve(a.size());
  for (const auto& x : a) v.push_back(x.is_null() ? std::numeric_limits<double>::quiet_NaN() : x.get<double>());
  return v;
}

// A kinematic field: integers as they are, doubles through doubles() (null is not finite).
template <class T>
std::vector<T> parse_field(const json& a) {
  if constexpr (std::is_same_v<T, double>)
    return doubles(a);
  else
    return a.get<std::vector<T>>();
}

Model parse_model(const std::string& path, const json& reply) {
  const json& m = reply.at("model");
  Model out;
  out.path = path;
  out.mujoco_version = reply.at("mujoco_version").get<std::string>();
  KinematicArrays& k = out.arrays;
  k.nq = m.at("nq");
  k.nv = m.at("nv");
  k.nbody = m.at("nbody");
  k.njnt = m.at("njnt");
  k.nsite = m.at("nsite");
  k.ngeom = m.at("ngeom");
#define ARMKIN_PARSE_NAMES(name, count, adr) k.name = get_vec<std::string>(m, #name);
  ARMKIN_KINEMATIC_NAMES(ARMKIN_PARSE_NAMES)
#undef ARMKIN_PARSE_NAMES
#define ARMKIN_PARSE_FIELD(type, name, count, per_row) k.name = parse_field<type>(m.at(#name));
  ARMKIN_KINEMATIC_FIELDS(ARMKIN_PARSE_FIELD)
#undef ARMKIN_PARSE_FIELD
  ActuatorArrays& a = out.actuators;
  a.nu = m.at("nu");
  a.names = get_vec<std::string>(m, "actuator_names");
  a.trntype = get_vec<int>(m, "actuator_trntype");
  a.trnid = get_vec<int>(m, "actuator_trnid");
  a.gainprm = doubles(m.at("actuator_gainprm"));
  a.biasprm = doubles(m.at("actuator_biasprm"));
  out.ngeom = m.at("ngeom");
  out.timestep = m.at("opt_timestep");
  out.warnings = get_vec<std::string>(reply, "warnings");

  // Sizes the chain code relies on: a short array would be read past its end.
  const auto need = [&](size_t got, long long want, const char* name) {
    if (static_cast<long long>(got) != want)
      throw InputError(std::string("MuJoCo 3 oracle: model field ") + name + " has " + std::to_string(got) +
                       " entries, expected " + std::to_string(want));
  };
  check_sizes(k, "MuJoCo 3 oracle");  // every kinematic field
  need(a.names.size(), a.nu, "actuator_names");
  need(a.trntype.size(), a.nu, "actuator_trntype");
  need(a.trnid.size(), 2LL * a.nu, "actuator_trnid");
  need(a.gainprm.size(), 3LL * a.nu, "actuator_gainprm");
  need(a.biasprm.size(), 3LL * a.nu, "actuator_biasprm");
  return out;
}

// Turns a JSON exception from a malformed reply into the one-line error of this bridge.
template <class F>
auto guarded(F&& f) {
  try {
    return f();
  } catch (const json::exception& e) {
    throw InputError(std::string("MuJoCo 3 oracle: unexpected reply (") + one_line(e.what()) + ")");
  }
}

Vec3 vec3(const json& a) {
  const auto v = doubles(a);
  if (v.size() != 3) throw InputError("MuJoCo 3 oracle: expected 3 numbers, got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

Mat3 mat3(const json& a) {
  const auto v = doubles(a);
  if (v.size() != 9) throw InputError("MuJoCo 3 oracle: expected 9 numbers, got " + std::to_string(v.size()));
  Mat3 m;
  std::copy(v.begin(), v.end(), m.begin());
  return m;
}

}  // namespace

std::string node_executable() {
  if (const char* env = std::getenv("ARMKIN_NODE"); env && *env) {
    if (!is_executable(env)) throw InputError(std::string("ARMKIN_NODE='") + env + "' is not an executable file; unset it to use node on PATH");
    return env;
  }
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  size_t start = 0;
  while (start <= dirs.size()) {
    size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = dirs.substr(start, end - start);
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "node";
    if (is_executable(candidate)) return candidate.string();
    start = end + 1;
  }
  throw InputError("node not found on PATH; install Node.js (scripts/setup.sh does)");
}

std::string oracle_script() {
  std::error_code ec;
  std::vector<fs::path> dirs;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share/armkin/oracle/mujoco3");
  dirs.emplace_back(ARMKIN_SOURCE_ORACLE_DIR);
  const fs::path* without_package = nullptr;
  for (const auto& d : dirs) {
    if (!fs::is_regular_file(d / "oracle.mjs", ec)) continue;
    if (fs::is_regular_file(d / "node_modules/mujoco-js/package.json", ec)) return (d / "oracle.mjs").string();
    if (!without_package) without_package = &d;
  }
  if (without_package)
    throw InputError("mujoco-js is not installed in " + without_package->string() +
                     "/node_modules; run `npm ci` in oracle/mujoco3 (scripts/setup.sh does)");
  throw InputError("the MuJoCo 3 oracle oracle.mjs was not found (looked in " + dirs.front().string() + " and " +
                   dirs.back().string() + ")");
}

Model load(const std::string& model_path) {
  const json reply = call({{"model", model_path}});
  return guarded([&] { return parse_model(model_path, reply); });
}

namespace {
void add_end_frame(json& request, const EndFrame& end) {
  if (end.kind == EndKind::kSite)
    request["site"] = end.name;
  else
    request["body"] = end.name;
}
}  // namespace

std::vector<mj::ReferencePose> references(const Model& model, const Chain& chain, const std::vector<double>& qs,
                                          Model* reloaded) {
  const int n = chain.dof();
  if (n == 0 || qs.size() % n != 0)
    throw InputError("oracle3::references: " + std::to_string(qs.size()) + " coordinates is not a whole number of " +
                     std::to_string(n) + "-coordinate poses");
  const size_t poses = qs.size() / n;
  json request{{"model", model.path}};
  add_end_frame(request, chain.end());
  json list = json::array();
  std::vector<double> qpos(model.arrays.nq);
  for (size_t k = 0; k < poses; ++k) {
    chain_to_qpos(chain, model.arrays, qs.data() + k * n, qpos.data());
    list.push_back(qpos);
  }
  request["poses"] = std::move(list);
  const json reply = call(request);

  return guarded([&] {
    Model compiled = parse_model(model.path, reply);
    const json& out = reply.at("poses");
    if (out.size() != poses)
      throw InputError("MuJoCo 3 oracle: asked for " + std::to_string(poses) + " poses, got " + std::to_string(out.size()));
    const int nv = compiled.arrays.nv;
    std::vector<mj::ReferencePose> refs(poses);
    for (size_t k = 0; k < poses; ++k) {
      const json& p = out[k];
      const Vec3 p_WE = vec3(p.at("site_xpos"));
      const Mat3 R_WE = mat3(p.at("site_xmat"));
      const std::vector<double> xpos = doubles(p.at("xpos")), xmat = doubles(p.at("xmat"));
      const std::vector<double> jacp = doubles(p.at("jacp")), jacr = doubles(p.at("jacr"));
      const std::vector<double> xanchor = doubles(p.at("xanchor")), xaxis = doubles(p.at("xaxis"));
      const size_t nbody = compiled.arrays.nbody, njnt = compiled.arrays.njnt;
      if (xpos.size() != 3 * nbody || xmat.size() != 9 * nbody || xanchor.size() != 3 * njnt ||
          xaxis.size() != 3 * njnt || jacp.size() != 3u * nv || jacr.size() != 3u * nv)
        throw InputError("MuJoCo 3 oracle: pose " + std::to_string(k) + " has arrays of the wrong size");
      mj::WorldArrays w;
      w.xpos = xpos.data();
      w.xmat = xmat.data();
      w.xanchor = xanchor.data();
      w.xaxis = xaxis.data();
      w.p_WE = p_WE.data();
      w.R_WE = R_WE.data();
      w.jacp = jacp.data();
      w.jacr = jacr.data();
      w.nv = nv;
      mj::gather_reference(chain, w, refs[k]);
    }
    if (reloaded) *reloaded = std::move(compiled);
    return refs;
  });
}

SettleReply settle(const std::string& model_path, const ChainSpec& end, const SettleRequest& request) {
  json req{{"model", model_path}};
  if (!end.body.empty())
    req["body"] = end.body;
  else
    req["site"] = end.site;
  json runs = json::array();
  for (const auto& run : request.runs) {
    if (run.steps < 0) throw InputError("settle: steps must be >= 0, got " + std::to_string(run.steps));
    json r{{"ctrl", run.ctrl}, {"steps", run.steps}};
    if (!run.qpos.empty()) r["qpos"] = run.qpos;
    runs.push_back(std::move(r));
  }
  json s{{"runs", std::move(runs)}, {"gravity_comp", request.gravity_comp}};
  if (request.gain_override)
    s["gain_override"] = {{"actuator_ids", request.gain_override->actuator_ids}, {"kp", request.gain_override->kp}};
  if (!request.floor_geom.empty()) s["floor_geom"] = request.floor_geom;
  req["settle"] = std::move(s);
  const json reply = call(req);

  return guarded([&] {
    SettleReply out;
    out.model = parse_model(model_path, reply);
    const json& list = reply.at("settle");
    if (list.size() != request.runs.size())
      throw InputError("MuJoCo 3 oracle: asked for " + std::to_string(request.runs.size()) + " settle runs, got " +
                       std::to_string(list.size()));
    for (const json& r : list) {
      SettleOutcome o;
      o.p_WE = vec3(r.at("site_xpos"));
      o.speed = r.at("site_speed").is_null() ? std::numeric_limits<double>::quiet_NaN() : r.at("site_speed").get<double>();
      o.floor_checked = !r.at("floor_contact").is_null();
      if (o.floor_checked) o.floor_contact = r.at("floor_contact").get<bool>();
      o.floor_contacts = r.at("floor_contacts");
      o.deepest_m = r.at("floor_deepest");
      o.self_contacts = r.at("self_contacts");
      o.qpos = doubles(r.at("qpos"));
      o.qvel = doubles(r.at("qvel"));
      o.ncon = r.at("ncon");
      o.time = r.at("time");
      out.runs.push_back(std::move(o));
    }
    return out;
  });
}

}  // namespace armkin::oracle3
