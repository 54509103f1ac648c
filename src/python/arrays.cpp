// NumPy input checks shared by the bindings.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "common.hpp"

namespace armkin::py_bind {

using F64C = py::array_t<double, py::array::c_style>;

namespace {
// "{q} of shape (N, 5)": a memory request's head, the parameter marked.
std::string marked_shape(const char* name, const py::array& a) {
  return experiments::param_mark(name) + " of shape " + shape_string(a);
}
}  // namespace

py::array_t<double> as_float64(py::handle h, const char* name, std::optional<experiments::MemoryRequest>* memory,
                               double out_per_row) {
  const auto outputs = [&](const py::array& a) {
    return out_per_row * 8 * static_cast<double>(a.ndim() == 2 ? a.shape(0) : 1);
  };
  // The common case first, at no cost: already float64 and C-contiguous.
  if (F64C::check_(h)) {
    auto a = py::reinterpret_borrow<py::array_t<double>>(h);
    if (memory) request_memory(*memory, outputs(a), marked_shape(name, a), "for its outputs");
    return a;
  }
  // NumPy's C API rather than py::array::ensure, which clears NumPy's MemoryError.
  const auto& api = py::detail::npy_api::get();
  auto a = py::reinterpret_steal<py::array>(api.PyArray_FromAny_(h.ptr(), nullptr, 0, 0, py::detail::npy_api::NPY_ARRAY_ENSUREARRAY_, nullptr));
  if (!a) {
    if (PyErr_ExceptionMatches(PyExc_MemoryError)) throw py::error_already_set();
    PyErr_Clear();
    throw ArgumentError(std::string(name) + " must be an array of numbers");
  }
  const char kind = a.dtype().kind();
  if (kind == 'c')
    throw ArgumentError(std::string(name) + " is complex (" + py::str(a.dtype()).cast<std::string>() +
                        "); armkin takes real numbers and will not drop the imaginary part");
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
    throw ArgumentError(std::string(name) + " has dtype " + py::str(a.dtype()).cast<std::string>() +
                        "; armkin takes real numbers (converted to float64)");
  if (F64C::check_(a)) {
    if (memory) request_memory(*memory, outputs(a), marked_shape(name, a), "for its outputs");
    return py::reinterpret_borrow<py::array_t<double>>(a);
  }
  if (memory)
    request_memory(*memory, 8 * static_cast<double>(a.size()) + outputs(a), marked_shape(name, a),
                   "for its float64 copy and its outputs");
  PyObject* descr = api.PyArray_DescrFromType_(py::detail::npy_api::NPY_DOUBLE_);  // FromAny steals it
  auto out = py::reinterpret_steal<py::array_t<double>>(api.PyArray_FromAny_(
      a.ptr(), descr, 0, 0,
      py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_ | py::detail::npy_api::NPY_ARRAY_FORCECAST_ |
          py::detail::npy_api::NPY_ARRAY_ENSUREARRAY_,
      nullptr));
  if (!out) throw py::error_already_set();  // NumPy's MemoryError, one line naming the size
  return out;
}

void request_memory(std::optional<experiments::MemoryRequest>& memory, double bytes, const std::string& head,
                    const std::string& what) {
  if (bytes < (1 << 20)) return;  // not worth the system calls
  memory.reset();
  memory.emplace(bytes, head + " needs", " " + what);
}

std::string shape_string(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s << (i ? ", " : "") << a.shape(i);
  s << (a.ndim() == 1 ? ",)" : ")");
  return s.str();
}

namespace {
// Whether values[0, count) holds a NaN or an infinity. Those have every exponent bit set, and
// only then does (bits & exponent) + 2^52 carry into the sign bit: an AND, an ADD and an OR per
// entry, which compilers vectorise even at SSE2 width (the obvious `(bits & exponent) ==
// exponent` compares 64-bit integers, which SSE2 cannot: GCC left that loop scalar, 5 ms per
// 10^6 poses of a batch, more than the C++ batch FK spends on them on two threads). Eight
// accumulators keep the ORs from forming one chain.
[[gnu::always_inline]] inline bool any_non_finite_body(const double* values, long count) {
  constexpr uint64_t kExponent = 0x7ff0000000000000ULL, kCarry = 0x0010000000000000ULL;
  uint64_t acc[8] = {};
  long i = 0;
  for (; i + 8 <= count; i += 8)
    for (int k = 0; k < 8; ++k) {
      uint64_t bits;
      std::memcpy(&bits, values + i + k, sizeof bits);
      acc[k] |= (bits & kExponent) + kCarry;
    }
  uint64_t any = 0;
  for (; i < count; ++i) {
    uint64_t bits;
    std::memcpy(&bits, values + i, sizeof bits);
    any |= (bits & kExponent) + kCarry;
  }
  for (uint64_t a : acc) any |= a;
  return (any >> 63) != 0;
}
bool any_non_finite_baseline(const double* values, long count) { return any_non_finite_body(values, count); }
#if defined(__x86_64__) || defined(__i386__)
// Four entries per instruction where the CPU has AVX2 (the batch checks 10^6 poses in blocks).
[[gnu::target("avx2")]] bool any_non_finite_avx2(const double* values, long count) {
  return any_non_finite_body(values, count);
}
const bool kHaveAvx2 = __builtin_cpu_supports("avx2");
#endif
bool any_non_finite(const double* values, long count) {
#if defined(__x86_64__) || defined(__i386__)
  if (kHaveAvx2) return any_non_finite_avx2(values, count);
#endif
  return any_non_finite_baseline(values, count);
}
}  // namespace

long first_non_finite(const double* values, long count) {
  if (!any_non_finite(values, count)) return -1;  // the index is looked for only when there is one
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
