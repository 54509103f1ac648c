# The Python module: `import armkin` for Python_EXECUTABLE (.venv's, or the one pip builds for).
# The package is assembled in ${ARMKIN_PYTHON_DIR}/armkin: the pure-Python files of python/armkin
# and the extension _armkin. Import it from the build tree with PYTHONPATH=build/python.
set(ARMKIN_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
if(SKBUILD)
  # The wheel's platlib is the install prefix: the package is armkin/ in site-packages.
  set(ARMKIN_PYTHON_PACKAGE_DIR armkin)
else()
  set(ARMKIN_PYTHON_INSTALL_DIR
      lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
      CACHE PATH "where cmake --install puts the armkin package, relative to the prefix")
  set(ARMKIN_PYTHON_PACKAGE_DIR ${ARMKIN_PYTHON_INSTALL_DIR}/armkin)
endif()

# pybind11's headers, copied into the build tree for the reason the MuJoCo headers are (top-level
# CMakeLists.txt): pip's temporary build environment has a new path every time.
set(ARMKIN_PYBIND11_STAGED_INCLUDE ${PROJECT_BINARY_DIR}/pybind11/include)
file(REMOVE_RECURSE ${ARMKIN_PYBIND11_STAGED_INCLUDE})
file(COPY ${pybind11_INCLUDE_DIR}/pybind11 DESTINATION ${ARMKIN_PYBIND11_STAGED_INCLUDE})
set_property(TARGET pybind11::pybind11_headers PROPERTY INTERFACE_INCLUDE_DIRECTORIES ${ARMKIN_PYBIND11_STAGED_INCLUDE})

file(GLOB ARMKIN_PYTHON_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/python/*.cpp)
# NO_EXTRAS: no link-time optimisation or stripping, so that ccache and the sanitizers work as
# for the rest of the build.
pybind11_add_module(armkin_python MODULE NO_EXTRAS ${ARMKIN_PYTHON_SOURCES})
target_link_libraries(armkin_python PRIVATE armkin_experiments)
target_compile_options(armkin_python PRIVATE ${ARMKIN_WARNINGS})
set_target_properties(armkin_python PROPERTIES
  OUTPUT_NAME _armkin
  LIBRARY_OUTPUT_DIRECTORY ${ARMKIN_PYTHON_DIR}/armkin)
# Installed, the extension finds libmujoco relative to itself: in a wheel, the mujoco package
# beside armkin in site-packages (the library `import mujoco` loads); in a cmake --install
# prefix, the copy in lib/.
if(SKBUILD)
  string(REPLACE "$ORIGIN/../../" "$ORIGIN/../" _module_pypi_rpath "${ARMKIN_PYPI_RPATH}")
  set_target_properties(armkin_python PROPERTIES INSTALL_RPATH "$ORIGIN/../mujoco${_module_pypi_rpath}")
else()
  file(RELATIVE_PATH _module_to_lib ${CMAKE_INSTALL_PREFIX}/${ARMKIN_PYTHON_PACKAGE_DIR}
       ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
  set_target_properties(armkin_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_module_to_lib}")
endif()

# The pure-Python part, copied on every build (cheap) so that edits show at once.
file(GLOB ARMKIN_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/armkin/*)
add_custom_target(armkin_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ARMKIN_PYTHON_DIR}/armkin
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${ARMKIN_PYTHON_FILES} ${ARMKIN_PYTHON_DIR}/armkin
  COMMENT "armkin Python package in ${ARMKIN_PYTHON_DIR}")
add_dependencies(armkin_python armkin_python_files)

# Where the embedded models and the CLI are, seen from the package, as relative paths: in the
# build tree the source tree's models/; installed, <prefix>/share/armkin/models and the CLI in
# <prefix>/bin (in a wheel: armkin/share/armkin/models and armkin/bin).
file(RELATIVE_PATH ARMKIN_PY_MODEL_REL ${ARMKIN_PYTHON_DIR}/armkin ${PROJECT_SOURCE_DIR}/models)
set(ARMKIN_PY_MODEL_DIR "\"${ARMKIN_PY_MODEL_REL}\"")
set(ARMKIN_PY_CLI "None")
configure_file(config.py.in ${ARMKIN_PYTHON_DIR}/armkin/_config.py @ONLY)
file(RELATIVE_PATH ARMKIN_PY_MODEL_REL
  ${CMAKE_INSTALL_PREFIX}/${ARMKIN_PYTHON_PACKAGE_DIR}
  ${CMAKE_INSTALL_PREFIX}/${ARMKIN_INSTALL_DATADIR}/models)
set(ARMKIN_PY_MODEL_DIR "\"${ARMKIN_PY_MODEL_REL}\"")
file(RELATIVE_PATH ARMKIN_PY_CLI_REL
  ${CMAKE_INSTALL_PREFIX}/${ARMKIN_PYTHON_PACKAGE_DIR}
  ${CMAKE_INSTALL_PREFIX}/${ARMKIN_INSTALL_BINDIR}/armkin)
set(ARMKIN_PY_CLI "\"${ARMKIN_PY_CLI_REL}\"")
configure_file(config.py.in ${CMAKE_CURRENT_BINARY_DIR}/install/_config.py @ONLY)

install(TARGETS armkin_python LIBRARY DESTINATION ${ARMKIN_PYTHON_PACKAGE_DIR})
install(FILES ${ARMKIN_PYTHON_FILES} ${CMAKE_CURRENT_BINARY_DIR}/install/_config.py
  DESTINATION ${ARMKIN_PYTHON_PACKAGE_DIR})

if(ARMKIN_BUILD_TESTS)
  # pytest over tests/python, on the module of this build. In a sanitized build the extension
  # needs the sanitizer runtimes loaded first (Python itself is not instrumented), and Python's
  # own allocations at exit are not leaks of ours.
  set(py_env "PYTHONPATH=${ARMKIN_PYTHON_DIR}" "ARMKIN_BINARY=$<TARGET_FILE:armkin>"
             "PYTHONDONTWRITEBYTECODE=1")
  if(ARMKIN_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
      OUTPUT_VARIABLE asan_lib OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so
      OUTPUT_VARIABLE ubsan_lib OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND py_env "LD_PRELOAD=${asan_lib}:${ubsan_lib}"
         "ASAN_OPTIONS=halt_on_error=1:detect_leaks=0"
         "ARMKIN_SANITIZED=1")
  endif()
  add_test(NAME python_pytest
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_pytest PROPERTIES ENVIRONMENT "${py_env}" TIMEOUT 900)
endif()
