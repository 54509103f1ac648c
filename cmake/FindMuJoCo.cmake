# Finds the MuJoCo C library by its header and shared library, so that Debian's libmujoco-dev
# (whose CMake config names a header directory the package does not ship) and a MuJoCo 3
# install (point CMAKE_PREFIX_PATH or MUJOCO_ROOT at it) are found the same way.
# Defines the imported target MuJoCo::MuJoCo.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h HINTS ${MUJOCO_ROOT} ENV MUJOCO_ROOT PATH_SUFFIXES include)
find_library(MUJOCO_LIBRARY NAMES mujoco HINTS ${MUJOCO_ROOT} ENV MUJOCO_ROOT PATH_SUFFIXES lib lib64)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(MuJoCo REQUIRED_VARS MUJOCO_LIBRARY MUJOCO_INCLUDE_DIR)
if(MuJoCo_FOUND AND NOT TARGET MuJoCo::MuJoCo)
  add_library(MuJoCo::MuJoCo UNKNOWN IMPORTED)
  set_target_properties(MuJoCo::MuJoCo PROPERTIES
    IMPORTED_LOCATION "${MUJOCO_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${MUJOCO_INCLUDE_DIR}")
endif()
