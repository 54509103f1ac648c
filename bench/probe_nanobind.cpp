// The floor under arm.fk's per-call cost with nanobind, for bench/python_bench.py: a float64 array
// in, a (3,) and a (3, 3) NumPy array out, with no kinematics, written the ordinary nanobind way.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <algorithm>

namespace nb = nanobind;

using In = nb::ndarray<const double, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
using Out = nb::ndarray<nb::numpy, double>;

NB_MODULE(armkin_probe_nanobind, m) {
  m.def(
      "bare_call",
      [](In q) {
        double* p = new double[3];
        double* R = new double[9];
        std::fill(p, p + 3, q.size() > 0 ? q.data()[0] : 0.0);
        std::fill(R, R + 9, 0.0);
        nb::capsule own_p(p, [](void* d) noexcept { delete[] static_cast<double*>(d); });
        nb::capsule own_R(R, [](void* d) noexcept { delete[] static_cast<double*>(d); });
        return nb::make_tuple(Out(p, {3}, own_p), Out(R, {3, 3}, own_R));
      },
      nb::arg("q"), "a bare nanobind call with the shapes of Arm.fk (no kinematics)");
}
