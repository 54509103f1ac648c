// armkin._armkin: the Python extension's entry. The pieces: the Arm class (arm.hpp and its
// files), the output cache (output_cache.hpp), the converters (converters.cpp, arrays.cpp),
// from_mujoco's arrays (model_arrays.cpp) and the experiments (experiments.cpp).
#include <pybind11/stl.h>

#include <algorithm>
#include <exception>
#include <new>

#include "arm.hpp"
#include "armkin/error.hpp"
#include "armkin/mujoco/version.hpp"
#include "output_cache.hpp"

namespace armkin::py_bind {

void init_module(py::module_& m) {
  m.doc() = "armkin's C++ core: kinematics of a MuJoCo arm, checked against MuJoCo.";
  // The import fails (ImportError) when the loaded libmujoco is not the one armkin was built with.
  try {
    mj::check_linked_version();
  } catch (const std::exception& e) {
    throw py::import_error(e.what());
  }

  static py::exception<ModelError> model_error(m, "ModelError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ModelError& e) {
      PyErr_SetString(model_error.ptr(), e.what());
    } catch (const experiments::MemoryLimitError& e) {
      PyErr_SetString(PyExc_MemoryError, e.what());
    } catch (const std::bad_alloc&) {
      PyErr_SetString(PyExc_MemoryError, experiments::out_of_memory().what());
    } catch (const ArgumentError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const py::cast_error& e) {
      // pybind11's own "Unable to cast Python instance" would be a RuntimeError.
      PyErr_SetString(PyExc_TypeError, e.what());
    }
  });

  add_arm(m);

  // The converters, for armkin.lerobot's arguments: the same rules and words as Arm's.
  m.def("_as_float64", [](py::handle x, py::handle name) { return as_float64(x, text_arg(name, "name", "").c_str()); },
        py::arg("x"), py::arg("name"), "x as a float64 array (ValueError naming `name` for complex or non-numeric x).");
  m.def("_real_number", [](py::handle x, py::handle name) { return real_number(x, text_arg(name, "name", "").c_str()); },
        py::arg("x"), py::arg("name"), "x as a float (TypeError naming `name` for anything but a real number).");
  m.def(
      "_optional_text",
      [](py::handle x, py::handle name, py::handle what) {
        return optional_text(x, text_arg(name, "name", "").c_str(), text_arg(what, "what", "").c_str());
      },
      py::arg("x"), py::arg("name"), py::arg("what"), "x, a str or None (TypeError naming `name` otherwise).");
  m.def(
      "_joint_names", [](py::handle x, py::handle name) { return joint_names_arg(x, text_arg(name, "name", "").c_str()); },
      py::arg("x"), py::arg("name"), "x, None or a list or tuple of str (TypeError naming `name` otherwise).");
  m.def("_check_path", [](py::handle x, py::handle name) { model_path_arg(x, text_arg(name, "name", "").c_str()); },
        py::arg("x"), py::arg("name"), "None when x is a file path (str or os.PathLike) as load takes one.");
  m.def("_output_cache", &output_cache_stats,
        "The cache of large batch outputs (see Arm.fk): {'blocks', 'bytes'} held now, free for the next "
        "batch, and the bounds {'max_blocks', 'max_bytes', 'min_array_bytes'}.");
  m.def(
      "_rotation_problem",
      [](py::handle R_in) {
        const Array R = as_float64(R_in, "rotation");
        if (R.ndim() != 2 || R.shape(0) != 3 || R.shape(1) != 3)
          throw ArgumentError("rotation must have shape (3, 3), got " + shape_string(R));
        Mat3 m3;
        std::copy(R.data(), R.data() + 9, m3.begin());
        return rotation_target_problem(m3);
      },
      py::arg("R"), "'' for a rotation matrix (orthonormal, determinant +1, within 1e-6), else what is wrong.");

  add_experiments(m);
}

}  // namespace armkin::py_bind

PYBIND11_MODULE(_armkin, m) { armkin::py_bind::init_module(m); }
