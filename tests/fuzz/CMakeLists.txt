# libFuzzer targets (scripts/fuzz.sh builds them in build-fuzz/ and runs them): the numeric-list
# parser, the --direction parser, model loading plus chain extraction from a recipe, URDF
# loading through both readers from a recipe, and the calibration CSV reader. The
# whole build carries ASan, UBSan and libFuzzer's coverage (set in the top-level CMakeLists).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ARMKIN_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++-14 (Debian clang-14, libclang-rt-14-dev)")
endif()

function(armkin_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/apps/armkin ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_options(${name} PRIVATE ${ARMKIN_WARNINGS})
endfunction()

# The parsers themselves are the experiments layer's (armkin/experiments/params.hpp); parse.cpp
# gives them the flags' spelling.
armkin_fuzzer(numbers_fuzz ${PROJECT_SOURCE_DIR}/apps/armkin/parse.cpp)
target_link_libraries(numbers_fuzz PRIVATE armkin_experiments)
armkin_fuzzer(direction_fuzz ${PROJECT_SOURCE_DIR}/apps/armkin/parse.cpp)
target_link_libraries(direction_fuzz PRIVATE armkin_experiments)
armkin_fuzzer(model_fuzz)
target_link_libraries(model_fuzz PRIVATE armkin_mujoco MuJoCo::MuJoCo)
armkin_fuzzer(urdf_fuzz)
target_link_libraries(urdf_fuzz PRIVATE armkin_mujoco armkin_urdf)
# The reader's errors are ParamErrors (params.cpp): the experiments library, not the file alone.
armkin_fuzzer(csv_fuzz)
target_link_libraries(csv_fuzz PRIVATE armkin_experiments)
# The one writer's target check and write (armkin/files.hpp), on paths in a scratch folder.
armkin_fuzzer(files_fuzz)
target_link_libraries(files_fuzz PRIVATE armkin_core)
