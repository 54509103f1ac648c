// Arm.fk's CPython fast path: one pose in, (p_WE, R_WE) out, with no pybind11 in the call.
#include <algorithm>
#include <cstring>
#include <vector>

#include "arm.hpp"

namespace armkin::py_bind {

PyObject* Arm::fk_fast(PyObject* q_in) noexcept {
  const int dof = n();
  const double* q = nullptr;
  double copy[kFastMaxDof];
  if (is_float64_c(q_in)) {
    const auto* a = py::detail::array_proxy(q_in);
    if (a->nd != 1 || a->dimensions[0] != dof) return kNotFast;
    q = reinterpret_cast<const double*>(a->data);
  } else if (PyList_CheckExact(q_in) || PyTuple_CheckExact(q_in)) {
    if (PySequence_Fast_GET_SIZE(q_in) != dof || dof > kFastMaxDof) return kNotFast;
    PyObject** items = PySequence_Fast_ITEMS(q_in);
    for (int c = 0; c < dof; ++c) {
      if (PyFloat_CheckExact(items[c])) {
        copy[c] = PyFloat_AS_DOUBLE(items[c]);
      } else if (PyLong_CheckExact(items[c])) {
        int overflow = 0;
        const long long v = PyLong_AsLongLongAndOverflow(items[c], &overflow);
        if (overflow != 0 || v > (1LL << 53) || v < -(1LL << 53)) return kNotFast;
        copy[c] = static_cast<double>(v);
      } else {
        return kNotFast;
      }
    }
    q = copy;
  } else {
    return kNotFast;
  }
  if (first_non_finite(q, dof) >= 0) return kNotFast;  // the binding raises the message
  forward_kinematics_end(chain(), q, fk_);
  const auto& api = py::detail::npy_api::get();
  static PyObject* const descr = api.PyArray_DescrFromType_(py::detail::npy_api::NPY_DOUBLE_);
  static constexpr Py_intptr_t kP[1] = {3}, kR[2] = {3, 3};
  Py_INCREF(descr);  // NewFromDescr steals a reference
  PyObject* p = api.PyArray_NewFromDescr_(api.PyArray_Type_, descr, 1, kP, nullptr, nullptr, 0, nullptr);
  if (!p) return nullptr;
  Py_INCREF(descr);
  PyObject* R = api.PyArray_NewFromDescr_(api.PyArray_Type_, descr, 2, kR, nullptr, nullptr, 0, nullptr);
  if (!R) {
    Py_DECREF(p);
    return nullptr;
  }
  std::memcpy(py::detail::array_proxy(p)->data, fk_.p_WE.data(), 3 * sizeof(double));
  std::memcpy(py::detail::array_proxy(R)->data, fk_.R_WE.data(), 9 * sizeof(double));
  PyObject* t = PyTuple_New(2);
  if (!t) {
    Py_DECREF(p);
    Py_DECREF(R);
    return nullptr;
  }
  PyTuple_SET_ITEM(t, 0, p);
  PyTuple_SET_ITEM(t, 1, R);
  return t;
}

namespace {

// Arm.fk as the class holds it: a METH_FASTCALL method that takes Arm::fk_fast's path for one
// positional q, and hands every other call (batches, other dtypes, keywords, bad input) to the
// pybind11 binding of Arm::fk, whose overhead (about 0.5 us here) is most of a single pose's cost.
PyObject* g_fk_binding = nullptr;  // that binding, the class's own until add_fk_method replaces it

PyObject* fk_method(PyObject* self, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  if (nargs == 1 && (kwnames == nullptr || PyTuple_GET_SIZE(kwnames) == 0)) {
    // The descriptor has checked that self is an Arm; its C++ object, when its __init__ has run.
    auto* inst = reinterpret_cast<py::detail::instance*>(self);
    if (inst->simple_layout && inst->simple_holder_constructed) {
      PyObject* r = static_cast<Arm*>(inst->simple_value_holder[0])->fk_fast(args[0]);
      if (r != Arm::kNotFast) return r;
    }
  }
  const Py_ssize_t total = nargs + (kwnames ? PyTuple_GET_SIZE(kwnames) : 0);
  std::vector<PyObject*> stack(static_cast<size_t>(total) + 1);
  stack[0] = self;
  std::copy(args, args + total, stack.begin() + 1);
  return PyObject_Vectorcall(g_fk_binding, stack.data(), static_cast<size_t>(nargs) + 1, kwnames);
}

}  // namespace

void add_fk_method(py::handle cls, const char* doc) {
  g_fk_binding = py::object(cls.attr("fk")).release().ptr();  // kept for the module's lifetime
  // The signature line makes inspect.signature(Arm.fk) work; the rest is fk's docstring.
  static const std::string text = std::string("fk($self, /, q, threads=None)\n--\n\n") + doc;
  static PyMethodDef def{"fk", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&fk_method)),
                         METH_FASTCALL | METH_KEYWORDS, text.c_str()};
  PyObject* method = PyDescr_NewMethod(reinterpret_cast<PyTypeObject*>(cls.ptr()), &def);
  if (!method) throw py::error_already_set();
  cls.attr("fk") = py::reinterpret_steal<py::object>(method);
}

}  // namespace armkin::py_bind
