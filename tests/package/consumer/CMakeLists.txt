# SPDX-License-Identifier: Apache-2.0
# A project of its own that uses an installed PowderTwin through find_package.
cmake_minimum_required(VERSION 3.25)
project(powdertwin_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(PowderTwin REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE PowderTwin::dem PowderTwin::analysis)
