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
if(ARMKIN_WITH_PYTHON)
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

# The Pinocchio peer (issue 28): PyPI's pin carries Pinocchio's C++ in a cmeel prefix of the venv
# (site-packages/cmeel.prefix), with its own boost and urdfdom. Only armkin_pinocchio_peer's one
# source sees that prefix's headers (PRIVATE, Eigen stays Debian's: the prefix holds none), and
# only libpinocchio_default is linked (no parser: no second urdfdom in a process that loads
# Debian's). Used by armkin-pinocchio-bench and its test; never installed, not in the CLI or the
# wheel, not in sanitized builds (the sanitized pass runs no peers). Same C++ string ABI
# (__cxx11 symbols in libpinocchio_default, as GCC 12 emits).
set(ARMKIN_PINOCCHIO_PEER OFF)
if(Python_EXECUTABLE AND NOT ARMKIN_SANITIZE)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_paths()['purelib'])"
    OUTPUT_VARIABLE ARMKIN_VENV_SITE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  set(ARMKIN_CMEEL_PREFIX ${ARMKIN_VENV_SITE}/cmeel.prefix)
  find_library(ARMKIN_PINOCCHIO_LIB pinocchio_default PATHS ${ARMKIN_CMEEL_PREFIX}/lib NO_DEFAULT_PATH)
  if(ARMKIN_PINOCCHIO_LIB AND EXISTS ${ARMKIN_CMEEL_PREFIX}/include/pinocchio/config.hpp)
    set(ARMKIN_PINOCCHIO_PEER ON)
  endif()
endif()
if(ARMKIN_PINOCCHIO_PEER)
  message(STATUS "Pinocchio peer: ${ARMKIN_PINOCCHIO_LIB}")
  add_library(armkin_pinocchio_peer STATIC pinocchio_peer.cpp)
  target_include_directories(armkin_pinocchio_peer SYSTEM PRIVATE ${ARMKIN_CMEEL_PREFIX}/include)
  target_include_directories(armkin_pinocchio_peer INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(armkin_pinocchio_peer PRIVATE PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION
    BOOST_MPL_LIMIT_LIST_SIZE=30 BOOST_MPL_LIMIT_VECTOR_SIZE=30)
  target_link_libraries(armkin_pinocchio_peer PUBLIC armkin_core PRIVATE ${ARMKIN_PINOCCHIO_LIB})
  add_executable(armkin-pinocchio-bench pinocchio_bench.cpp)
  target_link_libraries(armkin-pinocchio-bench PRIVATE armkin_pinocchio_peer armkin_mujoco)
  target_compile_options(armkin-pinocchio-bench PRIVATE ${ARMKIN_WARNINGS})
  set_target_properties(armkin-pinocchio-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
else()
  message(STATUS "Pinocchio peer: no pin wheel (cmeel.prefix) in the venv, or a sanitized build: not built")
endif()
if(ARMKIN_PINOCCHIO_PEER AND ARMKIN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(pinocchio_peer_test ${PROJECT_SOURCE_DIR}/tests/peers/pinocchio_peer_test.cpp)
  target_link_libraries(pinocchio_peer_test PRIVATE armkin_pinocchio_peer armkin_mujoco GTest::gtest_main)
  target_compile_definitions(pinocchio_peer_test PRIVATE ARMKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(pinocchio_peer_test PRIVATE ${ARMKIN_WARNINGS})
  gtest_discover_tests(pinocchio_peer_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  # The bench itself, quickly: it exits 1 when Pinocchio's arm is not armkin's (1e-14 m).
  add_test(NAME pinocchio_bench_quick COMMAND armkin-pinocchio-bench --quick)
elseif(ARMKIN_BUILD_TESTS AND NOT ARMKIN_SANITIZE)
  # The peers are part of the set-up (scripts/setup.sh): a Release build without them fails.
  add_test(NAME pinocchio_peer_missing COMMAND ${CMAKE_COMMAND} -E echo
    "no Pinocchio peer: the venv has no pin wheel (scripts/setup.sh installs requirements-peers.txt)")
  set_tests_properties(pinocchio_peer_missing PROPERTIES WILL_FAIL TRUE)
endif()
