// armkin.experiments: every CLI experiment as a function returning the dict that its --json
// prints. The JSON comes from the CLI's own to_json (apps/armkin), converted to Python objects;
// non-finite numbers become None, as they do in the printed JSON.
#include <pybind11/stl.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "armkin/error.hpp"
#include "armkin/experiments/bench.hpp"
#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/settle.hpp"
#include "cmd_bench.hpp"
#include "cmd_ik.hpp"
#include "cmd_jacobian_family.hpp"
#include "cmd_settle_family.hpp"
#include "common.hpp"
#include "cmd_break.hpp"
#include "cmd_fk_diff.hpp"

namespace armkin::py_bind {
namespace {

namespace ex = armkin::experiments;

py::object to_python(const nlohmann::json& j) {
  using T = nlohmann::json::value_t;
  switch (j.type()) {
    case T::boolean:
      return py::bool_(j.get<bool>());
    case T::number_integer:
      return py::int_(j.get<int64_t>());
    case T::number_unsigned:
      return py::int_(j.get<uint64_t>());
    case T::number_float: {
      const double v = j.get<double>();
      return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
    }
    case T::string:
      return py::str(j.get_ref<const std::string&>());
    case T::array: {
      py::list l;
      for (const auto& e : j) l.append(to_python(e));
      return l;
    }
    case T::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = to_python(v);
      return d;
    }
    default:
      return py::none();
  }
}

// The chain options every experiment takes (the CLI's --model, --site, --body, --joints).
struct ChainArgs {
  py::object model = py::none();
  std::string site = "gripperframe";
  std::optional<std::string> body;
  py::object joints = py::none();
};

template <class Config>
void apply(Config& c, const ChainArgs& a) {
  // No model: the embedded SO-101 as armkin.load finds it (an installed package's own copy; in a
  // build tree, None, and the library finds the source tree's).
  // The checks of armkin.load (module.cpp): an empty path, site or joint list is refused.
  py::object model = a.model;
  if (!model.is_none()) {
    c.model = model_path_arg(model, "model");
  } else {
    model = py::module_::import("armkin").attr("default_model_path")();
    if (!model.is_none()) c.model = py::str(py::module_::import("os").attr("fspath")(model)).cast<std::string>();
  }
  c.chain = make_spec(a.site, a.body, a.joints);
}

// Runs the experiment without the GIL and converts its JSON.
template <class Run>
py::object run(Run&& f) {
  nlohmann::json j;
  with_mujoco_messages([&] {
    py::gil_scoped_release release;
    j = f();
  });
  return to_python(j);
}

#define ARMKIN_CHAIN_ARGS                                                                        \
  py::arg("model") = py::none(), py::arg("site") = "gripperframe", py::arg("body") = py::none(), \
      py::arg("joints") = py::none()

constexpr const char* kChainDoc =
    "model (MJCF path, None: the embedded SO-101), site, body and joints choose the chain as in "
    "armkin.load. Returns the dict that the CLI's --json prints (SI units; non-finite figures are None). "
    "Raises ValueError with the CLI's one-line message for bad input.";

}  // namespace

void add_experiments(py::module_& parent) {
  py::module_ m = parent.def_submodule("_experiments", "the CLI's experiments, returning their --json dicts");
  using namespace pybind11::literals;

  m.def(
      "fk_diff",
      [](py::object model, std::string site, std::optional<std::string> body, py::object joints, int poses, uint64_t seed,
         std::string offsets_from) {
        ex::FkDiffConfig c;
        apply(c, {model, site, body, joints});
        c.poses = poses;
        c.seed = seed;
        c.offsets_from = ex::parse_offsets_from(offsets_from);
        return run([c] { return cli::to_json(ex::run_fk_diff(c)); });
      },
      ARMKIN_CHAIN_ARGS, "poses"_a = 2000, "seed"_a = 1, "offsets_from"_a = "compiled",
      (std::string("`armkin fk-diff`: armkin's FK against mj_kinematics over random poses (worst gaps in m). ") +
       kChainDoc)
          .c_str());

  m.def(
      "break_",
      [](py::object model, std::string site, std::optional<std::string> body, py::object joints,
         std::optional<std::pair<int, int>> swap, bool all_pairs, int poses, uint64_t seed) {
        ex::BreakConfig c;
        apply(c, {model, site, body, joints});
        if (swap) c.swap = std::array<int, 2>{swap->first, swap->second};
        c.all_pairs = all_pairs;
        c.poses = poses;
        c.seed = seed;
        return run([c] { return cli::to_json(ex::run_break(c)); });
      },
      ARMKIN_CHAIN_ARGS, "swap"_a = py::none(), "all_pairs"_a = false, "poses"_a = 2000, "seed"_a = 1,
      (std::string("`armkin break`: exchange two fixed offsets (swap=(i, j); None: upper_arm with lower_arm) and "
                   "measure the tip displacement, m. ") +
       kChainDoc)
          .c_str());

  m.def(
      "jacobian_diff",
      [](py::object model, std::string site, std::optional<std::string> body, py::object joints, int poses,
         uint64_t seed) {
        ex::JacobianDiffConfig c;
        apply(c, {model, site, body, joints});
        c.poses = poses;
        c.seed = seed;
        return run([c] { return cli::to_json(ex::run_jacobian_diff(c)); });
      },
      ARMKIN_CHAIN_ARGS, "poses"_a = 2000, "seed"_a = 1,
      (std::string("`armkin jacobian-diff`: analytic and complex-step Jacobians against mj_jacSite. ") + kChainDoc).c_str());

  m.def(
      "eps_sweep",
      [](py::object model, std::string site, std::optional<std::string> body, py::object joints,
         std::optional<std::vector<double>> eps, bool fine, int poses, uint64_t seed) {
        ex::EpsSweepConfig c;
        apply(c, {model, site, body, joints});
        if (eps) c.eps = *eps;
        c.fine = fine;
        c.poses = poses;
        c.seed = seed;
        return run([c] { return cli::to_json(ex::run_eps_sweep(c)); });
      },
      ARMKIN_CHAIN_ARGS, "eps"_a = py::none(), "fine"_a = false, "poses"_a = 200, "seed"_a = 1,
      (std::string("`armkin eps-sweep`: worst finite-difference error per step (m/rad) against mj_jacSite. ") + kChainDoc)
          .c_str());

  m.def(
      "rank",
      [](py::object model, std::string site, std::optional<std::string> body, py::object joints, int poses, uint64_t seed) {
        ex::RankConfig c;
        apply(c, {model, site, body, joints});
        c.poses = poses;
        c.seed = seed;
        return run([c] { return cli::to_json(ex::run_rank(c)); });
      },
      ARMKIN_CHAIN_ARGS, "poses"_a = 2000, "seed"_a = 1,
      (std::string("`armkin rank`: singular values of the Jacobian over random poses. ") + kChainDoc).c_str());

  m.def(
      "ik",
      [](py::object model, std::string site, std::optional<std::string> body, py::object joints,
         std::optional<std::vector<double>> target, std::optional<std::pair<std::string, std::vector<double>>> direction,
         std::optional<std::vector<double>> from_, std::string method, bool usable, int targets, uint64_t seed,
         bool compare_kdl) {
        const IkMethod m = parse_ik_method(method);
        if (target) {
          if (compare_kdl) throw InputError("--compare-kdl runs a batch of targets; drop --target");
          ex::IkSingleConfig c;
          apply(c, {model, site, body, joints});
          if (target->size() != 3) throw InputError("--target needs 3 numbers, got " + std::to_string(target->size()));
          c.target = {(*target)[0], (*target)[1], (*target)[2]};
          if (direction) {
            const std::string& a = direction->first;
            if (a != "x" && a != "y" && a != "z") throw InputError("unknown --direction axis; axes: x, y, z");
            if (direction->second.size() != 3) throw InputError("--direction must be three finite numbers");
            c.direction = ex::IkDirection{a[0] - 'x', {direction->second[0], direction->second[1], direction->second[2]}};
          }
          if (from_) c.from = *from_;
          c.method = m;
          c.usable = usable;
          c.seed = seed;
          return run([c] { return cli::to_json(ex::run_ik_single(c)); });
        }
        if (direction || from_) throw InputError("--direction and --from need --target (one target)");
        if (compare_kdl) {
          ex::IkCompareConfig c;
          apply(c, {model, site, body, joints});
          c.targets = targets;
          c.seed = seed;
          return run([c] { return cli::to_json(ex::run_ik_compare_kdl(c)); });
        }
        ex::IkBatchConfig c;
        apply(c, {model, site, body, joints});
        c.targets = targets;
        c.seed = seed;
        c.method = m;
        c.usable = usable;
        return run([c] { return cli::to_json(ex::run_ik_batch(c)); });
      },
      ARMKIN_CHAIN_ARGS, "target"_a = py::none(), "direction"_a = py::none(), "from_"_a = py::none(),
      "method"_a = "default", "usable"_a = false, "targets"_a = 200, "seed"_a = 1, "compare_kdl"_a = false,
      (std::string("`armkin ik`: with target=(x, y, z) m, one target (direction=(axis, (dx, dy, dz)), from_ = a seed); "
                   "else the lesson's batch of `targets` random reachable targets; compare_kdl=True: beside Orocos "
                   "KDL. method 'default' or 'dls'. ") +
       kChainDoc)
          .c_str());

  m.def(
      "settle",
      [](py::object model, std::string site, std::optional<std::string> body, py::object joints, int targets,
         uint64_t seed, double seconds, std::optional<double> kp, bool gravity_comp, double unsettled_speed,
         bool per_pose, std::string start, std::string method) {
        ex::SettleConfig c;
        c.start = ex::parse_settle_start(start);
        c.method = parse_ik_method(method);
        apply(c, {model, site, body, joints});
        c.targets = targets;
        c.seed = seed;
        c.seconds = seconds;
        c.kp = kp;
        c.gravity_comp = gravity_comp;
        c.unsettled_speed = unsettled_speed;
        return run([c, per_pose] { return cli::to_json(ex::run_settle(c), per_pose); });
      },
      ARMKIN_CHAIN_ARGS, "targets"_a = 200, "seed"_a = 1, "seconds"_a = 2.0, "kp"_a = py::none(),
      "gravity_comp"_a = false, "unsettled_speed"_a = ex::kUnsettledSpeed, "per_pose"_a = false, "start"_a = "home", "method"_a = "default",
      (std::string("`armkin settle`: IK solutions commanded to MuJoCo's position servos (kp in N m/rad, None: the "
                   "model's), `seconds` of physics, gaps per group in m. ") +
       kChainDoc)
          .c_str());

  m.def(
      "kp_sweep",
      [](py::object model, std::string site, std::optional<std::string> body, py::object joints, int targets,
         uint64_t seed, double seconds, bool gravity_comp, std::optional<std::vector<double>> kp_list,
         double unsettled_speed, std::string start, std::string method) {
        ex::KpSweepConfig c;
        c.start = ex::parse_settle_start(start);
        c.method = parse_ik_method(method);
        apply(c, {model, site, body, joints});
        c.targets = targets;
        c.seed = seed;
        c.seconds = seconds;
        c.gravity_comp = gravity_comp;
        if (kp_list) c.kp_list = *kp_list;
        c.unsettled_speed = unsettled_speed;
        return run([c] { return cli::to_json(ex::run_kp_sweep(c)); });
      },
      ARMKIN_CHAIN_ARGS, "targets"_a = 200, "seed"_a = 1, "seconds"_a = 2.0, "gravity_comp"_a = false,
      "kp_list"_a = py::none(), "unsettled_speed"_a = ex::kUnsettledSpeed, "start"_a = "home", "method"_a = "default",
      (std::string("`armkin kp-sweep`: the settle experiment at each servo gain of kp_list (N m/rad). ") + kChainDoc)
          .c_str());

  m.def(
      "ladder",
      [](py::object model, std::string site, std::optional<std::string> body, py::object joints, int targets,
         uint64_t seed, double seconds, std::string start, std::string method) {
        ex::LadderConfig c;
        c.start = ex::parse_settle_start(start);
        c.method = parse_ik_method(method);
        apply(c, {model, site, body, joints});
        c.targets = targets;
        c.seed = seed;
        c.seconds = seconds;
        return run([c] { return cli::to_json(ex::run_ladder(c)); });
      },
      ARMKIN_CHAIN_ARGS, "targets"_a = 200, "seed"_a = 1, "seconds"_a = 2.0, "start"_a = "home", "method"_a = "default",
      (std::string("`armkin ladder`: the error ladder from geometry to contact. ") + kChainDoc).c_str());

  m.def(
      "bench",
      [](py::object model, std::string site, std::optional<std::string> body, py::object joints, bool quick,
         uint64_t seed, std::optional<int> poses, std::optional<int> targets) {
        ex::BenchConfig c = quick ? ex::BenchConfig::quick() : ex::BenchConfig{};
        apply(c, {model, site, body, joints});
        c.seed = seed;
        if (poses) c.poses = *poses;
        if (targets) c.targets = *targets;
        return run([c] { return cli::to_json(ex::run_bench(c)); });
      },
      ARMKIN_CHAIN_ARGS, "quick"_a = false, "seed"_a = 1, "poses"_a = py::none(), "targets"_a = py::none(),
      (std::string("`armkin bench`: the C++ timings beside MuJoCo and KDL (ns, us, poses/s). ") + kChainDoc).c_str());
}

}  // namespace armkin::py_bind
