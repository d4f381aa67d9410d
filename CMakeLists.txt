# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(PowderTwin VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "DEM calibration toolkit for battery cathode powders")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
# Every program lands in build/bin so the README's paths hold.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(POWDERTWIN_BUILD_TESTS "Build the test suites" ON)
option(POWDERTWIN_BUILD_BENCH "Build the benchmarks" ON)
option(POWDERTWIN_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
option(POWDERTWIN_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Unity builds: the sources of a target are compiled eight to a translation unit, so the heavy
# headers (CLI11, nlohmann-json, GoogleTest, Qt, OpenCV) are parsed once per eight files. On two
# cores this is the difference between CI fitting its time or not; the DEM core opts out
# (libdem/CMakeLists.txt) so that its inner loops are compiled exactly as they are measured.
option(POWDERTWIN_UNITY_BUILD "Compile each target's sources in batches (faster builds)" ON)
if(POWDERTWIN_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(PowderTwinWarnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(GSL REQUIRED)
find_package(ZLIB REQUIRED)
find_package(NLopt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
# Qt serves the desktop application and the one chart path (gui/charts) that the CLI shares.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Svg Test Concurrent)

# Sanitizers on every target, so a report points into our code wherever it happens. A fuzz build
# also instruments the libraries for the fuzzer's coverage (the targets add -fsanitize=fuzzer).
if(POWDERTWIN_SANITIZE OR POWDERTWIN_BUILD_FUZZERS)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(POWDERTWIN_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

configure_file(cmake/Version.h.in ${PROJECT_BINARY_DIR}/generated/powdertwin/Version.h @ONLY)

include(PowderTwinPackage)

add_subdirectory(libdem)
add_subdirectory(libanalysis)
add_subdirectory(gui)
add_subdirectory(tools)

if(POWDERTWIN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()


