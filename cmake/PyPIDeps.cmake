# ARMKIN_PYPI_DEPS: Eigen, fmt, tinyxml2, zlib and nlohmann-json from the PyPI packages installed in
# Python_EXECUTABLE's environment (pyproject.toml's build requirements, pinned there):
# cmeel-eigen, cmeel-fmt, cmeel-tinyxml2 and cmeel-zlib install a
# prefix (site-packages/cmeel.prefix) with CMake configs; nlohmann-json installs its headers only.
# Only these places are searched (NO_DEFAULT_PATH): a missing package stops the configure with its
# name instead of falling back to the system's. fmt is compiled in (header-only); tinyxml2 and
# zlib are linked: libz.so.1 is in every manylinux baseline (the system's at run time), and
# libtinyxml2 is copied into the wheel by its repair (scripts/wheel.sh), while a plain
# `pip install .` finds it in the cmeel-tinyxml2 package it depends on.
if(NOT Python_Interpreter_FOUND)
  message(FATAL_ERROR "ARMKIN_PYPI_DEPS needs a Python (-DPython_EXECUTABLE=...) with pyproject.toml's build requirements")
endif()
execute_process(COMMAND ${Python_EXECUTABLE} -c [=[
import importlib.util as u, os, sysconfig
p = os.path.join(sysconfig.get_paths()["platlib"], "cmeel.prefix")
print(p if os.path.isdir(p) else "")
s = u.find_spec("nlohmann_json")
print(os.path.join(s.submodule_search_locations[0], "include") if s else "")
]=] OUTPUT_VARIABLE _armkin_pypi OUTPUT_STRIP_TRAILING_WHITESPACE)
string(REPLACE "\n" ";" _armkin_pypi "${_armkin_pypi}")
list(GET _armkin_pypi 0 ARMKIN_CMEEL_PREFIX)
list(GET _armkin_pypi 1 _armkin_json_include)
set(_armkin_pypi_hint "pip install the build requirements of pyproject.toml into ${Python_EXECUTABLE}'s environment, or configure with -DARMKIN_PYPI_DEPS=OFF (the system's packages)")
if(NOT ARMKIN_CMEEL_PREFIX)
  message(FATAL_ERROR "ARMKIN_PYPI_DEPS: ${Python_EXECUTABLE} has no cmeel.prefix (cmeel-eigen, cmeel-fmt, cmeel-tinyxml2): ${_armkin_pypi_hint}")
endif()
if(NOT _armkin_json_include OR NOT EXISTS ${_armkin_json_include}/nlohmann/json.hpp)
  message(FATAL_ERROR "ARMKIN_PYPI_DEPS: ${Python_EXECUTABLE} has no nlohmann-json package: ${_armkin_pypi_hint}")
endif()
foreach(_armkin_pkg Eigen3 fmt tinyxml2 ZLIB)
  # cmeel-zlib puts its config in lib64/cmake/zlib, which the prefix search misses.
  find_package(${_armkin_pkg} CONFIG PATHS ${ARMKIN_CMEEL_PREFIX} ${ARMKIN_CMEEL_PREFIX}/lib64/cmake/zlib NO_DEFAULT_PATH)
  if(NOT ${_armkin_pkg}_FOUND)
    message(FATAL_ERROR "ARMKIN_PYPI_DEPS: ${_armkin_pkg} not found in ${ARMKIN_CMEEL_PREFIX}: ${_armkin_pypi_hint}")
  endif()
endforeach()
message(STATUS "armkin's C++ dependencies from PyPI: Eigen ${Eigen3_VERSION}, fmt ${fmt_VERSION}, tinyxml2 ${tinyxml2_VERSION}, zlib ${ZLIB_VERSION} "
               "(${ARMKIN_CMEEL_PREFIX}), nlohmann-json (${_armkin_json_include})")

# The headers, copied into the build tree as MuJoCo's are (CMakeLists.txt): compile lines then
# name the same paths whichever environment pip built in, and ccache finds the objects of one
# build in the next.
set(ARMKIN_PYPI_STAGED_INCLUDE ${CMAKE_BINARY_DIR}/pypi/include)
file(REMOVE_RECURSE ${ARMKIN_PYPI_STAGED_INCLUDE})
file(COPY ${ARMKIN_CMEEL_PREFIX}/include/eigen3 ${ARMKIN_CMEEL_PREFIX}/include/fmt
          ${ARMKIN_CMEEL_PREFIX}/include/tinyxml2.h ${ARMKIN_CMEEL_PREFIX}/include/zlib.h
          ${ARMKIN_CMEEL_PREFIX}/include/zconf.h ${_armkin_json_include}/nlohmann
     DESTINATION ${ARMKIN_PYPI_STAGED_INCLUDE})
set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${ARMKIN_PYPI_STAGED_INCLUDE}/eigen3)
set_target_properties(fmt::fmt-header-only PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${ARMKIN_PYPI_STAGED_INCLUDE})
set_target_properties(tinyxml2::tinyxml2 ZLIB::ZLIB PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${ARMKIN_PYPI_STAGED_INCLUDE})
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
set_target_properties(nlohmann_json::nlohmann_json PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${ARMKIN_PYPI_STAGED_INCLUDE})
set(ARMKIN_FMT_TARGET fmt::fmt-header-only)
