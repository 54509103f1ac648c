find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per source file. ARMKIN_SOURCE_DIR lets tests read models/ and, when it is
# there, the reference data in ../shared/models.
function(armkin_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE armkin_experiments MuJoCo::MuJoCo GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    ARMKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ARMKIN_BINARY="$<TARGET_FILE:armkin>")
  target_compile_options(${name} PRIVATE ${ARMKIN_WARNINGS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
endfunction()

armkin_test(spatial_test)
armkin_test(chain_test mujoco_fixture.cpp)
armkin_test(fk_test mujoco_fixture.cpp)
armkin_test(jacobian_test mujoco_fixture.cpp)
armkin_test(random_test)
armkin_test(fk_diff_test mujoco_fixture.cpp)
armkin_test(cmd_fk_test mujoco_fixture.cpp)
armkin_test(models_test)
