# Finds the MuJoCo C library: its header directory and its shared library, always from one place,
# so that a header of one MuJoCo never meets the library of another (Debian's 2.2.2 headers stay
# installed in /usr/include beside any other MuJoCo). Defines the imported target MuJoCo::MuJoCo
# and MuJoCo_VERSION ("4.2.0", read from mjVERSION_HEADER).
#
# MUJOCO_ROOT (a variable or the environment) names a prefix that holds include/mujoco/mujoco.h
# and libmujoco.so* in lib/, lib64/ or the prefix itself. The last is the layout of the PyPI
# wheel's mujoco/ package directory, which ships only a versioned libmujoco.so.X.Y.Z; a release
# tarball or a source build's install prefix has the lib/ layout. With a root nothing else is
# searched. Without one, the system's (Debian's libmujoco-dev) is found.
if(NOT MUJOCO_ROOT AND DEFINED ENV{MUJOCO_ROOT})
  set(MUJOCO_ROOT "$ENV{MUJOCO_ROOT}")
endif()
# A new root (pip builds in a new temporary environment every time) forgets what the old one found.
if(NOT "${MUJOCO_ROOT}" STREQUAL "${_MUJOCO_ROOT_SEARCHED}")
  unset(MUJOCO_INCLUDE_DIR CACHE)
  unset(MUJOCO_LIBRARY CACHE)
  set(_MUJOCO_ROOT_SEARCHED "${MUJOCO_ROOT}" CACHE INTERNAL "the MUJOCO_ROOT that MUJOCO_LIBRARY was found in")
endif()
if(MUJOCO_ROOT)
  find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h PATHS "${MUJOCO_ROOT}" PATH_SUFFIXES include NO_DEFAULT_PATH)
  if(NOT MUJOCO_LIBRARY)
    # The unversioned name first (a tarball), then the wheel's versioned file.
    foreach(dir "${MUJOCO_ROOT}/lib" "${MUJOCO_ROOT}/lib64" "${MUJOCO_ROOT}")
      file(GLOB _mujoco_libs "${dir}/libmujoco.so" "${dir}/libmujoco.so.*")
      if(_mujoco_libs)
        list(SORT _mujoco_libs)
        list(GET _mujoco_libs 0 _mujoco_lib)
        set(MUJOCO_LIBRARY "${_mujoco_lib}" CACHE FILEPATH "the MuJoCo shared library" FORCE)
        break()
      endif()
    endforeach()
  endif()
else()
  find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  find_library(MUJOCO_LIBRARY NAMES mujoco)
endif()

if(MUJOCO_INCLUDE_DIR AND EXISTS "${MUJOCO_INCLUDE_DIR}/mujoco/mujoco.h")
  file(STRINGS "${MUJOCO_INCLUDE_DIR}/mujoco/mujoco.h" _mujoco_define REGEX "^#define mjVERSION_HEADER [0-9]+")
  string(REGEX REPLACE "^#define mjVERSION_HEADER ([0-9]+).*" "\\1" _mujoco_v "${_mujoco_define}")
  # 222 is 2.2.2 and 338 is 3.3.8; from 4.0 on, 4002000 is 4.2.0 (src/mujoco/version.cpp).
  if(_mujoco_v GREATER_EQUAL 1000000)
    math(EXPR _major "${_mujoco_v} / 1000000")
    math(EXPR _minor "${_mujoco_v} / 1000 % 1000")
    math(EXPR _patch "${_mujoco_v} % 1000")
  else()
    math(EXPR _major "${_mujoco_v} / 100")
    math(EXPR _minor "${_mujoco_v} / 10 % 10")
    math(EXPR _patch "${_mujoco_v} % 10")
  endif()
  set(MuJoCo_VERSION "${_major}.${_minor}.${_patch}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(MuJoCo REQUIRED_VARS MUJOCO_LIBRARY MUJOCO_INCLUDE_DIR VERSION_VAR MuJoCo_VERSION)
if(MuJoCo_FOUND AND NOT TARGET MuJoCo::MuJoCo)
  add_library(MuJoCo::MuJoCo SHARED IMPORTED)
  set_target_properties(MuJoCo::MuJoCo PROPERTIES
    IMPORTED_LOCATION "${MUJOCO_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${MUJOCO_INCLUDE_DIR}")
endif()
