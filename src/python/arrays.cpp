// NumPy input checks shared by the bindings.
#include <cmath>
#include <cstring>
#include <sstream>

#include "common.hpp"

namespace armkin::py_bind {

using F64C = py::array_t<double, py::array::c_style>;

py::array_t<double> as_float64(py::handle h, const char* name) {
  // The common case first, at no cost: already float64 and C-contiguous.
  if (F64C::check_(h)) return py::reinterpret_borrow<py::array_t<double>>(h);
  py::array a = py::array::ensure(h);
  if (!a) throw ArgumentError(std::string(name) + " must be an array of numbers");
  const char kind = a.dtype().kind();
  if (kind == 'c')
    throw ArgumentError(std::string(name) + " is complex (" + py::str(a.dtype()).cast<std::string>() +
                        "); armkin takes real numbers and will not drop the imaginary part");
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
    throw ArgumentError(std::string(name) + " has dtype " + py::str(a.dtype()).cast<std::string>() +
                        "; armkin takes real numbers (converted to float64)");
  auto out = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!out) throw py::error_already_set();
  return out;
}

std::string shape_string(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s << (i ? ", " : "") << a.shape(i);
  s << (a.ndim() == 1 ? ",)" : ")");
  return s.str();
}

long first_non_finite(const double* values, long count) {
  // A NaN or an infinity has every exponent bit set. The test is an OR over the bits, which the
  // compiler vectorises (a branch per entry, as in isfinite, it does not); the index is looked
  // for only when there is one.
  constexpr uint64_t kExponent = 0x7ff0000000000000ULL;
  uint64_t any = 0;
  for (long i = 0; i < count; ++i) {
    uint64_t bits;
    std::memcpy(&bits, values + i, sizeof bits);
    any |= static_cast<uint64_t>((bits & kExponent) == kExponent);
  }
  if (!any) return -1;
  for (long i = 0; i < count; ++i)
    if (!std::isfinite(values[i])) return i;
  return -1;
}

void throw_non_finite(const char* name, const double* values, long index, long row_length, const char* what) {
  std::ostringstream s;
  s << name << "[";
  if (row_length > 0)
    s << index / row_length << ", " << index % row_length;
  else
    s << index;
  s << "] is " << values[index] << "; " << what << " must be finite";
  throw ArgumentError(s.str());
}

}  // namespace armkin::py_bind
