# 3.21: PROJECT_IS_TOP_LEVEL (Debian 12 has 3.25; pip uses it, CMakeLists.txt's minimum being met).
cmake_minimum_required(VERSION 3.21)
project(armkin VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# `pip install .` (scikit-build-core, which sets SKBUILD) builds the Python package only: the
# module, the CLI and the libraries they need, no tests or benchmarks (pyproject.toml).
if(SKBUILD)
  set(ARMKIN_BUILD_TESTS OFF)
  set(ARMKIN_BUILD_BENCH OFF)
endif()

option(ARMKIN_SANITIZE "Build with AddressSanitizer and UBSan, halting on the first error" OFF)
# Inside a parent project (add_subdirectory, FetchContent) armkin builds its libraries only.
option(ARMKIN_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(ARMKIN_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(ARMKIN_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; a build directory of its own)" OFF)

include(GNUInstallDirs)

if(ARMKIN_SANITIZE)
  # -O1, as the sanitizers' authors advise: -O0 made Eigen's fits in the suite ~100x slower than
  # Release (one model-diff test took 5 minutes), and -O1 keeps every check and the stack traces.
  # -g1: the reports need functions, files and lines, not variables; line tables alone make the
  # objects half the size, and the builds and links faster.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

# The fuzz build instruments everything for libFuzzer's coverage, with ASan and UBSan halting on
# the first error; only the fuzz targets link libFuzzer's main.
if(ARMKIN_FUZZ)
  # -O1 and line tables only, as OSS-Fuzz builds its targets: clang's ASan and coverage build of
  # src/core/fk.cpp alone took 283 s of CPU at -O2, 239 s at -O1 (both with line tables).
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -O1 -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# --- Python and MuJoCo -----------------------------------------------------------------------
# The project's Python is the virtual environment scripts/setup.sh makes (.venv, pinned by
# requirements.txt); its mujoco package carries the MuJoCo C library and headers that armkin links
# by default, so that the Python module and `import mujoco` share one libmujoco.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/.venv/bin/python)
  set(Python_EXECUTABLE ${CMAKE_CURRENT_SOURCE_DIR}/.venv/bin/python CACHE FILEPATH "the Python the armkin module is built for")
endif()
find_package(Python 3.10 QUIET COMPONENTS Interpreter Development.Module NumPy)

# Which MuJoCo: pypi (the mujoco package of Python_EXECUTABLE, the default), system (Debian's
# libmujoco-dev, 2.2.2), or prefix (MUJOCO_ROOT: a release tarball or a source build's install).
set(ARMKIN_MUJOCO "pypi" CACHE STRING "the MuJoCo armkin links: pypi, system or prefix (with MUJOCO_ROOT)")
set_property(CACHE ARMKIN_MUJOCO PROPERTY STRINGS pypi system prefix)
if(ARMKIN_MUJOCO STREQUAL "pypi")
  if(NOT Python_Interpreter_FOUND)
    message(FATAL_ERROR "ARMKIN_MUJOCO=pypi needs a Python with the mujoco package (run scripts/setup.sh, "
                        "or give -DPython_EXECUTABLE=...); -DARMKIN_MUJOCO=system links Debian's libmujoco-dev")
  endif()
  # find_spec locates the package without importing it (an import would load the library).
  execute_process(COMMAND ${Python_EXECUTABLE} -c
    "import importlib.util as u; s = u.find_spec('mujoco'); print(s.submodule_search_locations[0] if s else '')"
    OUTPUT_VARIABLE ARMKIN_MUJOCO_PACKAGE_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT ARMKIN_MUJOCO_PACKAGE_DIR)
    message(FATAL_ERROR "ARMKIN_MUJOCO=pypi: ${Python_EXECUTABLE} has no mujoco package (pip install -r requirements.txt)")
  endif()
  set(MUJOCO_ROOT ${ARMKIN_MUJOCO_PACKAGE_DIR})
elseif(ARMKIN_MUJOCO STREQUAL "system")
  unset(MUJOCO_ROOT)
  unset(ENV{MUJOCO_ROOT})
elseif(ARMKIN_MUJOCO STREQUAL "prefix")
  if(NOT MUJOCO_ROOT AND NOT DEFINED ENV{MUJOCO_ROOT})
    message(FATAL_ERROR "ARMKIN_MUJOCO=prefix needs MUJOCO_ROOT, a prefix with include/mujoco/mujoco.h and lib/libmujoco.so")
  endif()
else()
  message(FATAL_ERROR "ARMKIN_MUJOCO is '${ARMKIN_MUJOCO}'; use pypi, system or prefix")
endif()
find_package(MuJoCo REQUIRED)
message(STATUS "armkin links MuJoCo ${MuJoCo_VERSION}: ${MUJOCO_LIBRARY} (headers ${MUJOCO_INCLUDE_DIR})")
if(ARMKIN_MUJOCO STREQUAL "pypi")
  # The package's headers, copied into the build tree: compile lines then name them by a path
  # inside the build directory, the same for build/, for pip's build-wheel/ and whatever
  # temporary environment pip built it in, so that ccache finds the objects of one in the other.
  # cmake --install puts them (and the library) into the prefix (below).
  set(ARMKIN_MUJOCO_STAGED_INCLUDE ${CMAKE_BINARY_DIR}/mujoco/include)
  file(REMOVE_RECURSE ${ARMKIN_MUJOCO_STAGED_INCLUDE})
  file(COPY ${MUJOCO_INCLUDE_DIR}/mujoco DESTINATION ${ARMKIN_MUJOCO_STAGED_INCLUDE})
  set_target_properties(MuJoCo::MuJoCo PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${ARMKIN_MUJOCO_STAGED_INCLUDE})
endif()
# --- C++ dependencies -------------------------------------------------------------------------
# Two sources: the system's (Debian's -dev packages: the source build, scripts/setup.sh), or the
# PyPI packages of Python_EXECUTABLE (ARMKIN_PYPI_DEPS, the default of `pip install .` and the
# wheel: pyproject.toml's pinned build requirements; cmake/PyPIDeps.cmake). CLI11 is vendored
# (third_party/CLI11) in both. tinyxml2 (the XML library MuJoCo itself uses) reads model files'
# text without MuJoCo.
set(_armkin_pypi_default OFF)
if(SKBUILD)  # scikit-build-core sets it to 2
  set(_armkin_pypi_default ON)
endif()
option(ARMKIN_PYPI_DEPS "Take Eigen, fmt, tinyxml2 and nlohmann-json from Python_EXECUTABLE's PyPI packages (cmeel-*, nlohmann-json), not the system" ${_armkin_pypi_default})
if(ARMKIN_PYPI_DEPS)
  include(PyPIDeps)
else()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(fmt REQUIRED)
  find_package(nlohmann_json REQUIRED)
  find_package(tinyxml2 REQUIRED)
  set(ARMKIN_FMT_TARGET fmt::fmt)
endif()
add_library(armkin_cli11 INTERFACE)
target_include_directories(armkin_cli11 SYSTEM INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/third_party/CLI11/include)
add_library(CLI11::CLI11 ALIAS armkin_cli11)
find_package(Threads REQUIRED)

# --- optional packages: ARMKIN_WITH_URDFDOM, ARMKIN_WITH_KDL (ARMKIN_WITH_PYTHON below) ---------
# Each is ON by default where the project's own set-up installs the package (scripts/setup.sh),
# and an option that is ON stops the configure with the package's name when it is missing: never
# a silent switch-off. `pip install .` (SKBUILD) builds whatever it finds instead, so that a
# pip install works on a machine without urdfdom or KDL; -DARMKIN_WITH_...=ON in CMAKE_ARGS (or
# pyproject's cmake.define) makes pip fail loudly too. The sanitized build leaves KDL out (below).
find_package(urdfdom QUIET)
find_package(orocos_kdl QUIET)
if(ARMKIN_PYPI_DEPS)
  # Off where the dependencies come from PyPI (the wheel): Debian's urdfdom and KDL would bring
  # Debian's tinyxml2, console_bridge and Eigen into the process beside the PyPI ones.
  set(_armkin_urdfdom_default OFF)
  set(_armkin_kdl_default OFF)
elseif(SKBUILD)
  set(_armkin_urdfdom_default ${urdfdom_FOUND})
  set(_armkin_kdl_default ${orocos_kdl_FOUND})
else()
  set(_armkin_urdfdom_default ON)
  if(ARMKIN_SANITIZE)
    set(_armkin_kdl_default OFF)
  else()
    set(_armkin_kdl_default ON)
  endif()
endif()
option(ARMKIN_WITH_URDFDOM "Build the urdfdom URDF reader (fk-diff --reader urdfdom; Debian: liburdfdom-dev)" ${_armkin_urdfdom_default})
option(ARMKIN_WITH_KDL "Build the Orocos KDL peer (ik --compare-kdl, bench; Debian: liborocos-kdl-dev)" ${_armkin_kdl_default})
if(ARMKIN_WITH_URDFDOM AND NOT urdfdom_FOUND)
  message(FATAL_ERROR "ARMKIN_WITH_URDFDOM is ON but urdfdom was not found: install it (Debian: "
                      "apt-get install liburdfdom-dev, or scripts/setup.sh), give its prefix in "
                      "CMAKE_PREFIX_PATH, or configure with -DARMKIN_WITH_URDFDOM=OFF")
endif()
if(ARMKIN_WITH_KDL AND NOT orocos_kdl_FOUND)
  message(FATAL_ERROR "ARMKIN_WITH_KDL is ON but Orocos KDL (orocos_kdl) was not found: install it "
                      "(Debian: apt-get install liborocos-kdl-dev, or scripts/setup.sh), give its prefix "
                      "in CMAKE_PREFIX_PATH, or configure with -DARMKIN_WITH_KDL=OFF")
endif()
# Not in sanitized builds: Debian's KDL and an ASan-instrumented Eigen disagree on who frees
# KDL's matrices, and ASan reports a bad free inside ChainIkSolverPos_LMA::CartToJnt. The
# comparison runs in the Release pass; the sanitized pass tests the without-KDL paths.
if(ARMKIN_WITH_KDL AND ARMKIN_SANITIZE)
  message(FATAL_ERROR "ARMKIN_WITH_KDL and ARMKIN_SANITIZE are both ON: Debian's KDL and an ASan build of "
                      "Eigen free each other's matrices differently; configure with -DARMKIN_WITH_KDL=OFF")
endif()
# The tests exercise both readers and the KDL comparison of every build that has it.
if(ARMKIN_BUILD_TESTS AND NOT ARMKIN_WITH_URDFDOM)
  message(FATAL_ERROR "the test suite needs urdfdom (fk-diff --reader urdfdom): install liburdfdom-dev, "
                      "or configure with -DARMKIN_BUILD_TESTS=OFF")
endif()

set(ARMKIN_WARNINGS -Wall -Wextra -Wpedantic)
# No absolute source path in what is installed (tests/consumer/run.sh checks): in the builds with
# debug information and asserts, __FILE__ and the debug information name armkin's files relative
# to the project. A Release build has neither (and keeps its ccache hits across checkouts).
add_compile_options($<$<CONFIG:Debug,RelWithDebInfo>:-ffile-prefix-map=${CMAKE_CURRENT_SOURCE_DIR}/=>)

# --- the library: core arithmetic (no MuJoCo), the MuJoCo bridge, the experiments -------------
# Sources are globbed per layer so that adding a file needs no edit here.
file(GLOB ARMKIN_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
file(GLOB ARMKIN_MUJOCO_SOURCES CONFIGURE_DEPENDS src/mujoco/*.cpp)
file(GLOB ARMKIN_EXPERIMENT_SOURCES CONFIGURE_DEPENDS src/experiments/*.cpp src/experiments/*/*.cpp)
file(GLOB ARMKIN_APP_SOURCES CONFIGURE_DEPENDS apps/armkin/*.cpp)

# armkin/version.hpp: the project's version, written once above (project()).
set(ARMKIN_GENERATED_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/include)
configure_file(cmake/version.hpp.in ${ARMKIN_GENERATED_INCLUDE}/armkin/version.hpp @ONLY)

add_library(armkin_core ${ARMKIN_CORE_SOURCES})
target_include_directories(armkin_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${ARMKIN_GENERATED_INCLUDE}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(armkin_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE tinyxml2::tinyxml2)
target_compile_options(armkin_core PRIVATE ${ARMKIN_WARNINGS})
# The FK kernel's builds (baseline, AVX2, AVX-512F with its FMA) must give the same bits: never fuse
# a multiply and an add into one rounding.
target_compile_options(armkin_core PRIVATE -ffp-contract=off)
set_target_properties(armkin_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)

add_library(armkin_mujoco ${ARMKIN_MUJOCO_SOURCES})
target_link_libraries(armkin_mujoco PUBLIC armkin_core PRIVATE MuJoCo::MuJoCo tinyxml2::tinyxml2)
# src/core/model_xml.hpp: the model-file DOM the pre-edit step shares with the text reader.
target_include_directories(armkin_mujoco PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(armkin_mujoco PRIVATE ${ARMKIN_WARNINGS})
# The embedded models are found above the running program (mj::default_model_path): the build
# tree gets the installed layout, share/armkin/models, as a link to the source tree's models/.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/armkin)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/models ${CMAKE_BINARY_DIR}/share/armkin/models SYMBOLIC)
set_target_properties(armkin_mujoco PROPERTIES EXPORT_NAME mujoco POSITION_INDEPENDENT_CODE ON)

# Rendering (src/mujoco/render.cpp): MuJoCo's own renderer, offscreen through OSMesa (Mesa's
# software OpenGL), which render.cpp loads at run time (dlopen), as MuJoCo's Python does: nothing
# links OSMesa, and where libOSMesa is missing `armkin render` says in one line to install
# libosmesa6. PNG files are written with zlib (src/mujoco/png.cpp); libpng, optional, only reads
# them back (the tests).
# Where the dependencies come from PyPI (the wheel), zlib is cmeel-zlib's (cmake/PyPIDeps.cmake;
# its libz.so.1 is in every manylinux baseline) and libpng is not looked for.
if(NOT ARMKIN_PYPI_DEPS)
  find_package(ZLIB REQUIRED)
  find_package(PNG)
endif()
target_link_libraries(armkin_mujoco PRIVATE ZLIB::ZLIB ${CMAKE_DL_LIBS})
if(PNG_FOUND)
  target_link_libraries(armkin_mujoco PRIVATE PNG::PNG)
  target_compile_definitions(armkin_mujoco PRIVATE ARMKIN_HAVE_PNG)
else()
  message(STATUS "libpng not found (Debian: libpng-dev): armkin writes pictures, but mj::decode_png cannot read them")
endif()

# The second URDF reader: urdfdom into a chain's arrays, without MuJoCo (src/urdf/). Without
# urdfdom, armkin::urdf::read_urdf says in one line that this build has no urdfdom.
if(ARMKIN_WITH_URDFDOM)
  add_library(armkin_urdf src/urdf/urdf_reader.cpp src/urdf/urdf_file.cpp)
  target_link_libraries(armkin_urdf PUBLIC armkin_core PRIVATE urdfdom::urdfdom_model)
else()
  add_library(armkin_urdf src/urdf/urdf_reader_none.cpp src/urdf/urdf_file.cpp)
  target_link_libraries(armkin_urdf PUBLIC armkin_core)
endif()
target_compile_options(armkin_urdf PRIVATE ${ARMKIN_WARNINGS})
set_target_properties(armkin_urdf PROPERTIES EXPORT_NAME urdf POSITION_INDEPENDENT_CODE ON)

add_library(armkin_experiments ${ARMKIN_EXPERIMENT_SOURCES})
# fmt: the experiments' tables and the lesson's report are text (armkin/experiments/tables.hpp).
target_link_libraries(armkin_experiments PUBLIC armkin_core armkin_mujoco armkin_urdf
                      $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:${ARMKIN_FMT_TARGET}>)
target_compile_options(armkin_experiments PRIVATE ${ARMKIN_WARNINGS})
set_target_properties(armkin_experiments PROPERTIES EXPORT_NAME experiments POSITION_INDEPENDENT_CODE ON)

# Orocos KDL, an optional peer for comparisons (ik --compare-kdl, the benchmarks); only src/kdl/
# includes it. armkin_kdl is installed (armkin::kdl, no headers) because the experiments library
# calls it, and the package config then finds orocos_kdl for its users.
if(ARMKIN_WITH_KDL)
  file(GLOB ARMKIN_KDL_SOURCES CONFIGURE_DEPENDS src/kdl/*.cpp)
  add_library(armkin_kdl STATIC ${ARMKIN_KDL_SOURCES})
  # kdl/kdl_chain.hpp is private to the build tree (src/), like the library itself.
  target_include_directories(armkin_kdl PUBLIC ${orocos_kdl_INCLUDE_DIRS}
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>)
  target_link_libraries(armkin_kdl PUBLIC armkin_core ${orocos_kdl_LIBRARIES})
  # The prebuilt KDL assumes glibc's 16-byte-aligned malloc; Eigen drops that assumption under
  # AddressSanitizer, and the two then free each other's blocks differently. Keep every Eigen user
  # that can meet KDL (all of them sit above this library) on KDL's side. A no-op without ASan.
  target_compile_definitions(armkin_kdl PUBLIC ARMKIN_HAVE_KDL EIGEN_MALLOC_ALREADY_ALIGNED=1)
  target_compile_options(armkin_kdl PRIVATE ${ARMKIN_WARNINGS})
  set_target_properties(armkin_kdl PROPERTIES EXPORT_NAME kdl POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(armkin_experiments PUBLIC armkin_kdl)
endif()

# --- the command-line tool -------------------------------------------------------------------
# Everything but main() is a library, so that the Python module returns the same JSON as --json and
# tests link the printers and the report writer instead of compiling apps/ sources. Not installed.
list(FILTER ARMKIN_APP_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(armkin_cli STATIC ${ARMKIN_APP_SOURCES})
target_include_directories(armkin_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/apps/armkin)
target_link_libraries(armkin_cli PUBLIC armkin_experiments ${ARMKIN_FMT_TARGET} nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_options(armkin_cli PRIVATE ${ARMKIN_WARNINGS})
set_target_properties(armkin_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_executable(armkin apps/armkin/main.cpp)
target_link_libraries(armkin PRIVATE armkin_cli)
target_compile_options(armkin PRIVATE ${ARMKIN_WARNINGS})
set_target_properties(armkin PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# --- install and export ----------------------------------------------------------------------
# Two layouts. `pip install .` (SKBUILD): the wheel's armkin/ package holds the module, the CLI
# (armkin/bin/armkin, run by the `armkin` entry point) and the embedded models
# (armkin/share/armkin/models, where the CLI looks beside its bin/), and links the libmujoco of
# the installed mujoco package through $ORIGIN-relative rpaths: one MuJoCo in the process.
# A plain `cmake --install`: the C++ package in the prefix, with the linked libmujoco and its
# headers copied into lib/ and include/ when it came from the mujoco package (ARMKIN_MUJOCO=pypi),
# and the binaries finding it through $ORIGIN/../lib: no rpath into the build tree or the venv.
if(SKBUILD)
  set(ARMKIN_PYPI_RPATH "")
  if(ARMKIN_PYPI_DEPS)
    # libtinyxml2 from the cmeel-tinyxml2 package, a dependency (pyproject.toml), beside armkin.
    set(ARMKIN_PYPI_RPATH ";$ORIGIN/../../cmeel.prefix/lib")
  endif()
  set(ARMKIN_INSTALL_BINDIR armkin/bin)
  set(ARMKIN_INSTALL_DATADIR armkin/share/armkin)
  # site-packages/armkin/bin/armkin -> site-packages/mujoco (and cmeel-tinyxml2's prefix)
  set_target_properties(armkin PROPERTIES INSTALL_RPATH "$ORIGIN/../../mujoco${ARMKIN_PYPI_RPATH}")
else()
  set(ARMKIN_INSTALL_BINDIR ${CMAKE_INSTALL_BINDIR})
  set(ARMKIN_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/armkin)
  file(RELATIVE_PATH _bin_to_lib ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
  set_target_properties(armkin PROPERTIES INSTALL_RPATH "$ORIGIN/${_bin_to_lib}")
endif()
install(TARGETS armkin RUNTIME DESTINATION ${ARMKIN_INSTALL_BINDIR})
install(DIRECTORY models/ DESTINATION ${ARMKIN_INSTALL_DATADIR}/models
  FILES_MATCHING PATTERN "*.xml" PATTERN "*.md")

set(ARMKIN_BUNDLE_MUJOCO OFF)
if(NOT SKBUILD)
  include(CMakePackageConfigHelpers)
  # The consumer's face (docs/conventions.md, "Installed headers"): the core (armkin::core), the
  # urdfdom reader (armkin::urdf) and the MuJoCo bridge (armkin::mujoco), with their headers in
  # armkin/ and armkin/mujoco/, the umbrellas armkin/armkin.hpp (the core) and armkin/mujoco.hpp (the
  # bridge), and the generated armkin/version.hpp.
  # The experiments (include/armkin/experiments/: the CLI's limits, the lesson's figures) are the
  # CLI's and the Python module's, which link them statically: neither their headers nor their
  # library (nor armkin_kdl, which only they call) are installed. Internal headers
  # (src/core/trig.hpp, src/kdl/kdl_chain.hpp) stay in src/.
  install(TARGETS armkin_core armkin_mujoco armkin_urdf EXPORT armkinTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/armkin DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
    PATTERN experiments EXCLUDE)
  install(FILES ${ARMKIN_GENERATED_INCLUDE}/armkin/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/armkin)
  # The MuJoCo of the mujoco package goes with armkin (its soname is its file name,
  # libmujoco.so.X.Y.Z); armkinConfig.cmake points find_dependency(MuJoCo) at the prefix.
  if(ARMKIN_MUJOCO STREQUAL "pypi")
    set(ARMKIN_BUNDLE_MUJOCO ON)
    install(FILES ${MUJOCO_LIBRARY} DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(DIRECTORY ${ARMKIN_MUJOCO_STAGED_INCLUDE}/mujoco DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
  # The licence and the credits of what armkin stands on (the wheel carries them in its dist-info).
  install(FILES LICENSE NOTICE DESTINATION ${CMAKE_INSTALL_DOCDIR})
  install(EXPORT armkinTargets NAMESPACE armkin:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/armkin)
  configure_package_config_file(cmake/armkinConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/armkinConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/armkin)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/armkinConfigVersion.cmake
    COMPATIBILITY SameMajorVersion)
  install(FILES cmake/FindMuJoCo.cmake ${CMAKE_CURRENT_BINARY_DIR}/armkinConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/armkinConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/armkin)
endif()

# --- the Python module (`import armkin`) -----------------------------------------------------
# pybind11 from the same Python environment (requirements.txt pins it).
# Asked on every configure: pip builds in a new temporary environment each time.
if(Python_FOUND)
  execute_process(COMMAND ${Python_EXECUTABLE} -m pybind11 --cmakedir
    OUTPUT_VARIABLE ARMKIN_PYBIND11_DIR OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(ARMKIN_PYBIND11_DIR)
    set(pybind11_DIR ${ARMKIN_PYBIND11_DIR} CACHE PATH "pybind11's CMake files" FORCE)
  endif()
endif()
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
# ON by default (pip needs it; scripts/setup.sh's .venv has pybind11 and numpy), and then a
# missing piece stops the configure. Not in sanitized builds by default: an ASan extension needs
# the sanitizer runtimes preloaded into an uninstrumented Python (python/CMakeLists.txt does that
# when the option is turned on).
if(ARMKIN_SANITIZE AND NOT SKBUILD)
  set(_armkin_python_default OFF)
else()
  set(_armkin_python_default ON)
endif()
option(ARMKIN_WITH_PYTHON "Build the Python module (needs Python_EXECUTABLE's pybind11 and numpy)" ${_armkin_python_default})
if(ARMKIN_WITH_PYTHON AND NOT (Python_FOUND AND pybind11_FOUND))
  if(NOT Python_FOUND)
    set(_armkin_python_missing "Python ${Python_EXECUTABLE} with its development files and NumPy (Debian: python3-dev; pip install numpy)")
  else()
    set(_armkin_python_missing "pybind11 in ${Python_EXECUTABLE} (pip install -r requirements.txt)")
  endif()
  message(FATAL_ERROR "ARMKIN_WITH_PYTHON is ON but ${_armkin_python_missing} was not found: run "
                      "scripts/setup.sh (it makes .venv), give -DPython_EXECUTABLE=..., or configure "
                      "with -DARMKIN_WITH_PYTHON=OFF")
endif()

if(ARMKIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(ARMKIN_WITH_PYTHON)
  add_subdirectory(python)
endif()

if(ARMKIN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(ARMKIN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
