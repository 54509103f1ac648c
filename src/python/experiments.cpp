// armkin.experiments: every CLI experiment as a function returning the dict that its --json
// prints. The JSON comes from the experiments layer's to_json (armkin/experiments/json.hpp),
// converted to Python objects; non-finite numbers become None, as they do in the printed JSON.
// The declared experiments (armkin/experiments/params.hpp) are run through `run`, with the values
// as text (armkin/experiments.py converts the keyword arguments by kind).
#include <pybind11/stl.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "armkin/error.hpp"
#include "armkin/experiments/json.hpp"
#include "armkin/experiments/params.hpp"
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
  py::object site = py::none();  // None: the default, unless body is given
  py::object body = py::none();
  py::object joints = py::none();
};

template <class Config>
void apply(Config& c, const ChainArgs& a) {
  // No model: the embedded SO-101 as armkin.load finds it (an installed package's own copy; in a
  // build tree, None, and the library finds the source tree's).
  // The checks of armkin.load (module.cpp): an empty path, site or joint list is refused.
  c.chain = make_spec(a.site, a.body, a.joints);
  py::object model = a.model;
  if (!model.is_none()) {
    c.model = model_path_arg(model, "model");
  } else {
    model = py::module_::import("armkin").attr("default_model_path")();
    if (!model.is_none()) c.model = model_path_arg(model, "model");
  }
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
  py::arg("model") = py::none(), py::arg("site") = py::none(), py::arg("body") = py::none(), \
      py::arg("joints") = py::none()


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
      [](const std::string& command, py::object model, py::object site, py::object body, py::object joints,
         const std::map<std::string, std::string>& values) {
        const ex::Experiment* e = ex::find_experiment(command);
        if (!e) throw ArgumentError("no declared experiment '" + command + "'");
        ex::Args args(e->params());
        if (e->params().chain)
          apply(args, {model, site, body, joints});
        else if (e->params().model_only)
          apply(args, {model, py::none(), py::none(), py::none()});  // the model alone
        for (const auto& [name, text] : values) {
          if (!e->params().find(name)) throw ArgumentError(command + " has no parameter '" + name + "'");
          args.set(name, text);
        }
        return run([args, command] { return ex::run_experiment(command, args); });
      },
      "command"_a, ARMKIN_CHAIN_ARGS, "values"_a = std::map<std::string, std::string>{},
      "runs a declared experiment with its parameter values as text; returns its --json dict");

}

}  // namespace armkin::py_bind
