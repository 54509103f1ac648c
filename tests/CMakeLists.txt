find_package(GTest REQUIRED)
include(GoogleTest)

# What every test program compiles the same way: the include paths, the definitions (ARMKIN_SOURCE_DIR
# lets tests read models/ and, when it is there, the reference data in ../shared/models) and the
# libraries. An interface target, so that the shared helpers below compile once for all tests.
add_library(armkin_test_settings INTERFACE)
target_link_libraries(armkin_test_settings INTERFACE armkin_cli armkin_experiments MuJoCo::MuJoCo GTest::gtest)
# src/ for the internal headers that some tests check directly (core/trig.hpp).
target_include_directories(armkin_test_settings INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(armkin_test_settings INTERFACE
  ARMKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ARMKIN_BINARY="$<TARGET_FILE:armkin>")
target_compile_options(armkin_test_settings INTERFACE ${ARMKIN_WARNINGS})

# The shared helpers (the MuJoCo fixture, whose global environment turns MuJoCo's warnings into
# failures), compiled once and linked into every test program. An object library, so that the
# environment's registration is linked even where a test calls nothing of the file.
add_library(armkin_test_support OBJECT mujoco_fixture.cpp)
target_link_libraries(armkin_test_support PUBLIC armkin_test_settings)

# One test executable per source file.
function(armkin_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE armkin_test_support GTest::gtest_main)
  if(ARMKIN_SANITIZE)
    # Mesa's own process-lifetime allocations (the renderer's OSMesa) are not leaks of armkin's.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200 ENVIRONMENT
                         "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
  endif()
endfunction()

# Every tests/*_test.cpp is its own executable.
file(GLOB ARMKIN_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(test_source ${ARMKIN_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  armkin_test(${test_name})
endforeach()

# The installed library and tool, used from outside through find_package.
set(consumer_flags "")
if(ARMKIN_SANITIZE)
  set(consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME install_consumer COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install_consumer PROPERTIES ENVIRONMENT "CONSUMER_CXX_FLAGS=${consumer_flags}" TIMEOUT 600)

# The parsers of outside text live with the command line (apps/armkin/parse.cpp); their test
# builds that file as the tool does.
target_sources(parse_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/armkin/parse.cpp)
target_include_directories(parse_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/armkin)

# The speed-ratio comparison of two builds (scripts/bench-compare.py), run on the tool against
# itself: it reads every key it needs from `bench --json` and groups the runs. The limit is wide
# open, since three rounds of one build against itself judge nothing; so the runs are --quick
# (the same keys, 0.4 s a run instead of several). Not in sanitized builds, whose bench leaves KDL out.
if(NOT ARMKIN_SANITIZE)
  add_test(NAME bench_compare_runs
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/bench-compare.py --rounds 3 --limit 99 --quick
                   $<TARGET_FILE:armkin> $<TARGET_FILE:armkin>)
  set_tests_properties(bench_compare_runs PROPERTIES
                       PASS_REGULAR_EXPRESSION "IK vs KDL LMA +[0-9.]+ +[0-9.]+ +[-+][0-9.]+%" TIMEOUT 300)
  # Bad input: one line naming the valid range (exit 2), before any run.
  add_test(NAME bench_compare_bad_rounds
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/bench-compare.py --rounds 0
                   $<TARGET_FILE:armkin> $<TARGET_FILE:armkin>)
  set_tests_properties(bench_compare_bad_rounds PROPERTIES
                       PASS_REGULAR_EXPRESSION "^bench-compare: --rounds must be >= 1 and --limit in \\(0, 100\\)\n$" TIMEOUT 60)
endif()

# The map of sources to their tests (docs/testing.md) against the tracked files: a source with
# neither a test file of its name nor a row, or a row naming a test file or source that is not there.
if(Python_Interpreter_FOUND)
  add_test(NAME test_map COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_map_test.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(test_map PROPERTIES TIMEOUT 60)
endif()
