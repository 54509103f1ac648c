// armkin.experiments: every CLI experiment as a function returning the dict that its --json
// prints. The JSON comes from the experiments layer's to_json (armkin/experiments/json.hpp),
// converted to Python objects; non-finite numbers become None, as they do in the printed JSON.
// The declared experiments (armkin/experiments/params.hpp) are run through `run`, with the values
// as text (armkin/experiments.py converts the keyword arguments by kind); the others below.
#include <pybind11/stl.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "armkin/error.hpp"
#include "armkin/experiments/bench.hpp"
#include "armkin/experiments/lesson.hpp"
#include "armkin/experiments/fk_diff.hpp"
#include "armkin/experiments/ik.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/params.hpp"
#include "armkin/experiments/jacobian.hpp"
#include "armkin/experiments/settle.hpp"
#include "common.hpp"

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
      "params", [] { return to_python(ex::params_json()); },
      "every declared experiment: command, python_name, help and its parameters (name, kind, default as "
      "text, unit, min, max, choices, help, positional (a CLI positional argument's name, '' for an option), "
      "optional, required)");
  m.def(
      "run",
      [](const std::string& command, py::object model, std::string site, std::optional<std::string> body,
         py::object joints, const std::map<std::string, std::string>& values) {
        const ex::Experiment* e = ex::find_experiment(command);
        if (!e) throw ArgumentError("no declared experiment '" + command + "'");
        ex::Args args(e->params());
        if (e->params().chain) apply(args, {model, site, body, joints});
        for (const auto& [name, text] : values) {
          if (!e->params().find(name)) throw ArgumentError(command + " has no parameter '" + name + "'");
          args.set(name, text);
        }
        return run([args, command] { return ex::run_experiment(command, args); });
      },
      "command"_a, ARMKIN_CHAIN_ARGS, "values"_a = std::map<std::string, std::string>{},
      "runs a declared experiment with its parameter values as text; returns its --json dict");

  m.def(
      "bench",
      [](py::object model, std::string site, std::optional<std::string> body, py::object joints, bool quick,
         const std::string& seed, std::optional<int> poses, std::optional<int> targets) {
        ex::BenchConfig c = quick ? ex::BenchConfig::quick() : ex::BenchConfig{};
        apply(c, {model, site, body, joints});
        c.seed = ex::parse_seed(seed);
        if (poses) c.poses = *poses;
        if (targets) c.targets = *targets;
        return run([c] { return ex::to_json(ex::run_bench(c)); });
      },
      // seed as the text armkin/experiments.py made of it (value_text): the declared ones' words.
      ARMKIN_CHAIN_ARGS, "quick"_a = false, "seed"_a = "1", "poses"_a = py::none(), "targets"_a = py::none(),
      (std::string("`armkin bench`: the C++ timings beside MuJoCo and KDL (ns, us, poses/s). ") + kChainDoc).c_str());

  m.def(
      "lesson",
      [](py::object model, const std::string& seed, bool quick) {
        struct {
          std::string model;
          ChainSpec chain;
        } where;  // the lesson's chain is the model's gripper frame; only the model is chosen
        apply(where, {model, "gripperframe", std::nullopt, py::none()});
        ex::LessonConfig c;
        c.model = where.model;
        c.seed = ex::parse_seed(seed);
        c.quick = quick;
        return run([c] {
          nlohmann::json j = ex::to_json(ex::run_lesson(c));
          j["pictures"] = nlohmann::json::array();  // the report and its pictures are the CLI's
          j["pictures_note"] = ex::kPicturesLeftOut;
          return j;
        });
      },
      "model"_a = py::none(), "seed"_a = "1", "quick"_a = false,
      "`armkin lesson`: every experiment of the lesson, the lesson's figures beside ours (rows, verdicts, the "
      "error ladder) and each experiment's JSON. Returns the dict that `armkin lesson --no-render --json` prints "
      "(the CLI also writes the report directory and draws the pictures). model: MJCF path, None: the "
      "embedded SO-101. quick: small counts, a few seconds. Raises ValueError for bad input.");
}

}  // namespace armkin::py_bind
