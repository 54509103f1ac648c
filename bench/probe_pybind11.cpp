// The floor under arm.fk's per-call cost with pybind11, for bench/python_bench.py: a float64 array
// in, a (3,) and a (3, 3) array out, with no kinematics, written the ordinary pybind11 way.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <vector>

namespace py = pybind11;

PYBIND11_MODULE(armkin_probe_pybind11, m) {
  m.def(
      "bare_call",
      [](py::array_t<double, py::array::c_style | py::array::forcecast> q) {
        py::array_t<double> p(3), R(std::vector<py::ssize_t>{3, 3});
        std::fill(p.mutable_data(), p.mutable_data() + 3, q.size() > 0 ? q.data()[0] : 0.0);
        std::fill(R.mutable_data(), R.mutable_data() + 9, 0.0);
        return py::make_tuple(std::move(p), std::move(R));
      },
      py::arg("q"), "a bare pybind11 call with the shapes of Arm.fk (no kinematics)");
}
