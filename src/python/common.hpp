// Shared pieces of the Python bindings: the exception types and NumPy input checks.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <stdexcept>
#include <type_traits>
#include <optional>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/experiments/limits.hpp"
#include "armkin/mujoco/messages.hpp"

namespace armkin::py_bind {

namespace py = pybind11;

// Raised as armkin.ModelError (a ValueError): the model file, or a name in it, is wrong.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Raised as ValueError: an argument has the wrong shape, dtype or value.
class ArgumentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// True when o is a NumPy array of native float64 in C order: the input read in place.
inline bool is_float64_c(PyObject* o) {
  const auto& api = py::detail::npy_api::get();
  if (!api.PyArray_Check_(o)) return false;
  const auto* a = py::detail::array_proxy(o);
  const auto* d = py::detail::array_descriptor_proxy(a->descr);
  return d->type_num == py::detail::npy_api::NPY_DOUBLE_ && d->byteorder != '>' &&
         (a->flags & py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_) != 0;
}

// A new, uninitialised float64 array of shape dims[0, nd), made through NumPy's C API directly
// (the single-pose calls return two of them, and their cost is most of the call's).
inline py::array_t<double> new_float64(int nd, const Py_intptr_t* dims) {
  const auto& api = py::detail::npy_api::get();
  static PyObject* const descr = api.PyArray_DescrFromType_(py::detail::npy_api::NPY_DOUBLE_);
  Py_INCREF(descr);  // NewFromDescr steals a reference
  PyObject* a = api.PyArray_NewFromDescr_(api.PyArray_Type_, descr, nd, dims, nullptr, nullptr, 0, nullptr);
  if (!a) throw py::error_already_set();
  return py::reinterpret_steal<py::array_t<double>>(a);
}

// A float64, C-contiguous array holding `name`'s values: the argument itself when it already is
// one (no copy), else a converted copy. Real numbers of any dtype (bool, integers, floats) are
// converted; complex numbers, strings and objects raise ValueError rather than lose a part.
// With `memory`, the copy and `out_per_row` doubles a row (rows: the first dimension of a 2-d
// array, else 1) of the outputs the caller then allocates are checked against the memory budget
// first (MemoryError naming `name` and the size), and *memory holds that request.
py::array_t<double> as_float64(py::handle h, const char* name,
                               std::optional<experiments::MemoryRequest>* memory = nullptr, double out_per_row = 0);
// The request for `bytes` (MemoryError when over the budget: "q of shape (N, 5) needs 29 GB for
// its outputs, over the ..."; head names the parameter marked, "{q} of shape (N, 5)"), held in
// memory; below 1 MiB nothing is checked.
void request_memory(std::optional<experiments::MemoryRequest>& memory, double bytes, const std::string& head,
                    const std::string& what);

// "(5,)" or "(2, 5)".
std::string shape_string(const py::array& a);

// The index of the first non-finite entry of values[0, count), or -1.
long first_non_finite(const double* values, long count);
// Raises ValueError for that entry: "q[3] is nan; joint coordinates must be finite" (with
// row_length > 0 the index is shown as [row, column]).
[[noreturn]] void throw_non_finite(const char* name, const double* values, long index, long row_length,
                                   const char* what);

void add_experiments(py::module_& m);

// The checked converters every binding's arguments go through (converters.cpp): each binding takes
// py::object, so that pybind11's many-line "incompatible function arguments" never reaches a
// user. A wrong type raises a one-line TypeError naming the parameter and what it takes; a wrong
// value a ValueError, with the CLI's words where the rule is the CLI's.
//
// The chain arguments of armkin.load, from_mujoco and every experiment: site and body (None: not
// given), joints (None, or a list or tuple of str), resolved by experiments::chain_spec, the CLI's
// rule: both site and body, or an empty one, raise ValueError.
ChainSpec make_spec(py::handle site, py::handle body, py::handle joints);
// None, or a list or tuple of str.
std::optional<std::vector<std::string>> joint_names_arg(py::handle joints, const char* name);
// A model path named `name`: str or os.PathLike (bytes: TypeError); "" or a NUL byte raises
// ValueError.
std::string model_path_arg(py::handle path, const char* name);
// model_path_arg, or for None the embedded SO-101 as armkin.default_model_path finds it (ModelError
// when it is absent): what Arm(), armkin.load() and their path=None mean.
std::string model_or_embedded(py::handle path, const char* name);
// A str (`what`: what it names, for the message); None gives nullopt in optional_text.
std::string text_arg(py::handle v, const char* name, const char* what);
std::optional<std::string> optional_text(py::handle v, const char* name, const char* what);
// True or False (numpy.bool_ too).
bool flag_arg(py::handle v, const char* name);
// A seed: any Python or NumPy int, in the CLI's range and words (experiments::parse_seed).
uint64_t seed_arg(py::handle v, const char* name);
// A real number (TypeError for a str, a complex, a bool, ...), a whole number within [lo, hi]
// (TypeError for 1.5; ValueError, naming the range, for 10**12): never pybind11's RuntimeError.
double real_number(py::handle v, const char* name);
long long whole_number(py::handle v, const char* name, long long lo, long long hi);
// v's type for a TypeError ("int", "numpy.ndarray").
std::string type_name(py::handle v);
// Runs f with MuJoCo's messages taken off stdout (MuJoCo prints its warnings there, which a
// program's own output would carry): each warning becomes a Python RuntimeWarning ("MuJoCo
// warning: ..."), after f returns; a MuJoCo error raises ValueError. Call with the GIL held.
template <class F>
auto with_mujoco_messages(F&& f) -> decltype(f()) {
  std::vector<std::string> warnings;
  auto warn = [&] {
    for (const auto& w : warnings)
      if (PyErr_WarnEx(PyExc_RuntimeWarning, ("MuJoCo warning: " + w).c_str(), 1) != 0) throw py::error_already_set();
  };
  if constexpr (std::is_void_v<decltype(f())>) {
    {
      mj::MessageSink sink;
      f();
      warnings = sink.warnings();
    }
    warn();
  } else {
    mj::MessageSink sink;
    auto result = f();
    warnings = sink.warnings();
    warn();
    return result;
  }
}

// The largest max_iterations / max_restarts that Arm.ik takes.
inline constexpr long long kMaxIkIterations = 1'000'000;

// from_mujoco's arrays (model_arrays.cpp): the names of the MjModel attributes that are read (the
// fields of ARMKIN_KINEMATIC_FIELDS, then the name addresses of ARMKIN_KINEMATIC_NAMES), and a
// KinematicArrays from them: sizes {nq, nv, nbody, njnt, nsite, ngeom}, arrays {field: array},
// names the model's names buffer. Raises ModelError for a wrong size, index or non-finite number.
std::vector<std::string> kinematic_field_names();
KinematicArrays kinematic_arrays_from(const py::dict& sizes, const py::dict& arrays, const py::bytes& names);

}  // namespace armkin::py_bind
