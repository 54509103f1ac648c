# armkin-bench: Google Benchmark timings of armkin's FK, Jacobian and IK on the SO-101, beside
# mj_kinematics and (when Orocos KDL was found) KDL's solvers.
find_package(benchmark REQUIRED)

add_executable(armkin-bench armkin_bench.cpp)
target_link_libraries(armkin-bench PRIVATE armkin_experiments MuJoCo::MuJoCo benchmark::benchmark)
target_compile_options(armkin-bench PRIVATE ${ARMKIN_WARNINGS})
# KDL comes through armkin_experiments (armkin_kdl, with ARMKIN_HAVE_KDL) when it was found.
set_target_properties(armkin-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The binding-library probes for bench/python_bench.py: the same bare call (a float64 array in, a
# (3,) and a (3, 3) array out) through pybind11 and through nanobind, both from the venv, built
# as the module is (Release, no size optimisation, no LTO). Imported from build/bench/probes;
# never installed.
if(ARMKIN_BUILD_PYTHON)
  set(ARMKIN_PROBE_DIR ${CMAKE_BINARY_DIR}/bench/probes)
  pybind11_add_module(armkin_probe_pybind11 MODULE NO_EXTRAS probe_pybind11.cpp)
  set_target_properties(armkin_probe_pybind11 PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARMKIN_PROBE_DIR})
  execute_process(COMMAND ${Python_EXECUTABLE} -m nanobind --cmake_dir
    OUTPUT_VARIABLE ARMKIN_NANOBIND_DIR OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(ARMKIN_NANOBIND_DIR)
    set(nanobind_DIR ${ARMKIN_NANOBIND_DIR} CACHE PATH "nanobind's CMake files" FORCE)
    find_package(nanobind CONFIG QUIET)
  endif()
  if(nanobind_FOUND)
    nanobind_add_module(armkin_probe_nanobind NOMINSIZE NOSTRIP probe_nanobind.cpp)
    set_target_properties(armkin_probe_nanobind PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARMKIN_PROBE_DIR})
  else()
    message(STATUS "nanobind not found in ${Python_EXECUTABLE}: no armkin_probe_nanobind")
  endif()
endif()
