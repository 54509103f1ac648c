// The checked converters every binding's arguments go through (common.hpp).
#include <string>
#include <vector>

#include "armkin/experiments/params.hpp"
#include "common.hpp"

namespace armkin::py_bind {

std::string type_name(py::handle v) {
  const py::handle t(reinterpret_cast<PyObject*>(Py_TYPE(v.ptr())));
  const std::string module = py::str(t.attr("__module__")), name = py::str(t.attr("__qualname__"));
  return module == "builtins" ? name : module + "." + name;
}

std::string text_arg(py::handle v, const char* name, const char* what) {
  if (!py::isinstance<py::str>(v))
    throw py::type_error(std::string(name) + " must be a str (" + what + "), got " + type_name(v));
  return v.cast<std::string>();
}

std::optional<std::string> optional_text(py::handle v, const char* name, const char* what) {
  if (v.is_none()) return std::nullopt;
  if (!py::isinstance<py::str>(v))
    throw py::type_error(std::string(name) + " must be a str (" + what + ") or None, got " + type_name(v));
  return v.cast<std::string>();
}

bool flag_arg(py::handle v, const char* name) {
  if (py::isinstance<py::bool_>(v) || type_name(v) == "numpy.bool_" || type_name(v) == "numpy.bool")
    return PyObject_IsTrue(v.ptr()) == 1;
  throw py::type_error(std::string(name) + " must be True or False, got " + type_name(v));
}

uint64_t seed_arg(py::handle v, const char* name) {
  const py::object n = py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr()));
  if (!n || py::isinstance<py::bool_>(v)) {
    PyErr_Clear();
    throw py::type_error(std::string(name) + " must be a whole number (0 to 18446744073709551615), got " + type_name(v));
  }
  return experiments::parse_seed(py::str(n).cast<std::string>(), name);  // the CLI's range and words
}

// The chain arguments, converted, then the one rule both faces call (experiments::chain_spec).
std::optional<std::vector<std::string>> joint_names_arg(py::handle joints, const char* name) {
  if (joints.is_none()) return std::nullopt;
  if (py::isinstance<py::str>(joints))
    throw ArgumentError(std::string(name) + " must be a list of joint names, not one string");
  if (!py::isinstance<py::list>(joints) && !py::isinstance<py::tuple>(joints))
    throw py::type_error(std::string(name) + " must be a list of joint names (str) or None, got " + type_name(joints));
  std::vector<std::string> names;
  for (py::handle j : joints) {
    if (!py::isinstance<py::str>(j))
      throw py::type_error(std::string(name) + " must be joint names (str), got " + type_name(j));
    names.push_back(j.cast<std::string>());
  }
  return names;
}

ChainSpec make_spec(py::handle site, py::handle body, py::handle joints) {
  return experiments::chain_spec(optional_text(site, "site", "a site name"), optional_text(body, "body", "a body name"),
                                 joint_names_arg(joints, "joints"));
}

std::string model_path_arg(py::handle path, const char* name) {
  const py::module_ os = py::module_::import("os");
  const auto refuse = [&](const std::string& got) {
    throw py::type_error(std::string(name) + " must be a file path (str or os.PathLike), got " + got);
  };
  // bytes are refused, as the experiments' text parameters refuse them: one kind of path for
  // every function (os.fsdecode gives the str of a bytes path).
  if (py::isinstance<py::bytes>(path)) refuse("bytes (decode it with os.fsdecode)");
  if (!py::isinstance<py::str>(path) && !py::isinstance(path, os.attr("PathLike"))) refuse(type_name(path));
  const py::object text = os.attr("fspath")(path);
  if (!py::isinstance<py::str>(text)) refuse(type_name(path) + " whose os.fspath is " + type_name(text));
  // The OS's bytes, as open() encodes a str (undecodable names arrive as surrogate escapes).
  const std::string p = os.attr("fsencode")(text).cast<std::string>();
  if (p.empty())
    throw ArgumentError(std::string(name) + " is empty; give a model file, or None for the embedded SO-101");
  if (p.find('\0') != std::string::npos) throw ArgumentError(std::string(name) + " contains a NUL byte; no file name has one");
  return p;
}

double real_number(py::handle v, const char* name) {
  if (py::isinstance<py::bool_>(v) || !PyNumber_Check(v.ptr()) || PyComplex_Check(v.ptr()))
    throw py::type_error(std::string(name) + " must be a real number, got " + type_name(v));
  const double x = PyFloat_AsDouble(v.ptr());
  if (x == -1 && PyErr_Occurred()) {
    const bool overflow = PyErr_ExceptionMatches(PyExc_OverflowError);
    PyErr_Clear();
    if (overflow) throw ArgumentError(std::string(name) + " is too large for a float64");
    throw py::type_error(std::string(name) + " must be a real number, got " + type_name(v));  // an array, ...
  }
  return x;
}

long long whole_number(py::handle v, const char* name, long long lo, long long hi) {
  const py::object n = py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr()));
  const std::string range = std::to_string(lo) + " to " + std::to_string(hi);
  if (!n || py::isinstance<py::bool_>(v)) {
    PyErr_Clear();
    throw py::type_error(std::string(name) + " must be a whole number (" + range + "), got " + type_name(v));
  }
  int overflow = 0;
  const long long x = PyLong_AsLongLongAndOverflow(n.ptr(), &overflow);
  if (overflow != 0 || x < lo || x > hi)
    throw ArgumentError(std::string(name) + " " + py::str(n).cast<std::string>() + " is out of range; use " + range);
  return x;
}

std::string model_or_embedded(py::handle path, const char* name) {
  if (!path.is_none()) return model_path_arg(path, name);
  // The package's own lookup (beside an installed package; a build tree's names the source
  // tree's models/), not the library's, which looks beside the program: here the interpreter.
  const py::object found = py::module_::import("armkin").attr("default_model_path")();
  if (found.is_none())
    throw ModelError("the embedded SO-101 model was not found beside the armkin package (" +
                     py::str(py::module_::import("armkin").attr("__file__")).cast<std::string>() + "); give a model file");
  return model_path_arg(found, name);
}

}  // namespace armkin::py_bind
