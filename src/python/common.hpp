// Shared pieces of the Python bindings: the exception types and NumPy input checks.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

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

// A float64, C-contiguous array holding `name`'s values: the argument itself when it already is
// one (no copy), else a converted copy. Real numbers of any dtype (bool, integers, floats) are
// converted; complex numbers, strings and objects raise ValueError rather than lose a part.
py::array_t<double> as_float64(py::handle h, const char* name);

// "(5,)" or "(2, 5)".
std::string shape_string(const py::array& a);

// The index of the first non-finite entry of values[0, count), or -1.
long first_non_finite(const double* values, long count);
// Raises ValueError for that entry: "q[3] is nan; joint coordinates must be finite" (with
// row_length > 0 the index is shown as [row, column]).
[[noreturn]] void throw_non_finite(const char* name, const double* values, long index, long row_length,
                                   const char* what);

void add_experiments(py::module_& m);

}  // namespace armkin::py_bind
