cmake_minimum_required(VERSION 3.25)
project(salsa VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Release keeps asserts: a broken invariant must fail fast (DESIGN.md, errors).
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

option(SALSA_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SALSA_BUILD_BENCH "Build the Google Benchmark programs" ON)
# `make sanitize`: AddressSanitizer + UndefinedBehaviorSanitizer in their own
# build folder. Any UB report is fatal (no recovery), like an ASan report.
option(SALSA_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(SALSA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()
# The libFuzzer targets (tests/fuzz), with the sanitizers: clang only. The code
# their inputs reach gets libFuzzer's coverage instrumentation (see below).
option(SALSA_FUZZ "Build the libFuzzer targets (clang, with SALSA_SANITIZE)" OFF)
if(SALSA_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SALSA_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d saliency)
find_package(mujoco REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
# Boost.Math (header-only): the sweep's statistics (chi-square, normal, Wilcoxon).
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)

include(cmake/salsa_module.cmake)
include(cmake/version.cmake)

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(harness)
if(SALSA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# libFuzzer's coverage (-fsanitize=fuzzer-no-link) only where the fuzz targets'
# inputs go: the harness's readers and parsers, the detector, and every options
# check the scenario loader calls. Elsewhere (the filter's Eigen code, the
# simulator) it would only slow the unit tests that share this build
# (`make sanitize`): test_core_slam ran 2x longer with it.
if(SALSA_FUZZ)
  foreach(lib salsa_harness salsa_harness_io salsa_core_saliency salsa_core_features)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  set_source_files_properties(
    core/mapping/grid_options.cc core/slam/ekf_options.cc core/slam/slam_options.cc
    core/stereo/stereo_options.cc sim/options.cc
    TARGET_DIRECTORY salsa_core_mapping salsa_core_slam salsa_core_stereo salsa_sim
    PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
  add_subdirectory(tests/fuzz)
endif()

# The deterministic recipe that makes the scene's textures (not built by default).
add_subdirectory(assets)
