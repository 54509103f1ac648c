# The Python module: `import armkin` with /usr/bin/python3 (see the top-level CMakeLists.txt).
# The package is assembled in ${ARMKIN_PYTHON_DIR}/armkin: the pure-Python files of python/armkin
# and the extension _armkin. Import it from the build tree with PYTHONPATH=build/python.
set(ARMKIN_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set(ARMKIN_PYTHON_INSTALL_DIR
    lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
    CACHE PATH "where cmake --install puts the armkin package, relative to the prefix")

file(GLOB ARMKIN_PYTHON_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/python/*.cpp)
# NO_EXTRAS: no link-time optimisation or stripping, so that ccache and the sanitizers work as
# for the rest of the build.
pybind11_add_module(armkin_python MODULE NO_EXTRAS ${ARMKIN_PYTHON_SOURCES})
target_link_libraries(armkin_python PRIVATE armkin_cli)
target_compile_options(armkin_python PRIVATE ${ARMKIN_WARNINGS})
set_target_properties(armkin_python PROPERTIES
  OUTPUT_NAME _armkin
  LIBRARY_OUTPUT_DIRECTORY ${ARMKIN_PYTHON_DIR}/armkin)

# The pure-Python part, copied on every build (cheap) so that edits show at once.
file(GLOB ARMKIN_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/armkin/*)
add_custom_target(armkin_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ARMKIN_PYTHON_DIR}/armkin
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${ARMKIN_PYTHON_FILES} ${ARMKIN_PYTHON_DIR}/armkin
  COMMENT "armkin Python package in ${ARMKIN_PYTHON_DIR}")
add_dependencies(armkin_python armkin_python_files)

# Where the embedded models are, seen from the package: in the build tree the library finds them
# in the source tree; installed, they are in <prefix>/share/armkin/models.
set(ARMKIN_PY_MODEL_DIR "None")
configure_file(config.py.in ${ARMKIN_PYTHON_DIR}/armkin/_config.py @ONLY)
file(RELATIVE_PATH ARMKIN_PY_MODEL_REL
  ${CMAKE_INSTALL_PREFIX}/${ARMKIN_PYTHON_INSTALL_DIR}/armkin
  ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/armkin/models)
set(ARMKIN_PY_MODEL_DIR "\"${ARMKIN_PY_MODEL_REL}\"")
configure_file(config.py.in ${CMAKE_CURRENT_BINARY_DIR}/install/_config.py @ONLY)

install(TARGETS armkin_python LIBRARY DESTINATION ${ARMKIN_PYTHON_INSTALL_DIR}/armkin)
install(FILES ${ARMKIN_PYTHON_FILES} ${CMAKE_CURRENT_BINARY_DIR}/install/_config.py
  DESTINATION ${ARMKIN_PYTHON_INSTALL_DIR}/armkin)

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
