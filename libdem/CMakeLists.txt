# SPDX-License-Identifier: Apache-2.0
# libdem: the DEM core. Depends on Eigen, OpenMP and HDF5 only; knows nothing of analysis or GUI.
# Each sub-folder lists its own sources in Sources.cmake (appended to POWDERTWIN_DEM_SOURCES).
set(POWDERTWIN_DEM_SOURCES)
file(GLOB _dem_source_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/Sources.cmake)
foreach(_list IN LISTS _dem_source_lists)
  include(${_list})
endforeach()

add_library(powdertwin_dem ${POWDERTWIN_DEM_SOURCES})
add_library(PowderTwin::dem ALIAS powdertwin_dem)
# UNITY_BUILD OFF: one translation unit per source, so inlining in the contact loops is the one
# the benchmarks measured (the top-level unity build would change it).
set_target_properties(powdertwin_dem PROPERTIES EXPORT_NAME dem OUTPUT_NAME powdertwin-dem UNITY_BUILD OFF)
target_include_directories(powdertwin_dem PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/powdertwin>)
target_link_libraries(powdertwin_dem
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX HDF5::HDF5
  PRIVATE $<BUILD_INTERFACE:powdertwin_warnings>)
target_compile_options(powdertwin_dem PRIVATE $<$<CONFIG:Release>:-O3>)
# sqrt without errno: the contact loop only takes roots of non-negative numbers, and a sqrt
# that may set errno cannot be vectorised.
target_compile_options(powdertwin_dem PRIVATE -fno-math-errno)
# The contact loop is the speed of every calibration run: let the compiler use the build
# machine's vector units (and FMA): results stay bit-identical run to run on one machine, but
# may differ in the last digits between CPUs.
option(POWDERTWIN_NATIVE_ARCH "Compile libdem for the build machine's CPU (-march=native)" ON)
if(POWDERTWIN_NATIVE_ARCH AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(powdertwin_dem PRIVATE -march=native)
endif()

install(TARGETS powdertwin_dem EXPORT PowderTwinTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
powdertwin_install_headers(libdem)
