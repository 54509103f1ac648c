# armkin-bench: Google Benchmark timings of armkin's FK, Jacobian and IK on the SO-101, beside
# mj_kinematics and (when Orocos KDL was found) KDL's solvers.
find_package(benchmark REQUIRED)

add_executable(armkin-bench armkin_bench.cpp)
target_link_libraries(armkin-bench PRIVATE armkin_experiments MuJoCo::MuJoCo benchmark::benchmark)
target_compile_options(armkin-bench PRIVATE ${ARMKIN_WARNINGS})
# KDL comes through armkin_experiments (armkin_kdl, with ARMKIN_HAVE_KDL) when it was found.
set_target_properties(armkin-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
