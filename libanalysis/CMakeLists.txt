# SPDX-License-Identifier: Apache-2.0
# libanalysis: measurement readers and evaluation, comparison, calibration, export.
# Each sub-folder lists its own sources in Sources.cmake (appended to POWDERTWIN_ANALYSIS_SOURCES).
set(POWDERTWIN_ANALYSIS_SOURCES)
file(GLOB _analysis_source_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/Sources.cmake)
foreach(_list IN LISTS _analysis_source_lists)
  include(${_list})
endforeach()

add_library(powdertwin_analysis ${POWDERTWIN_ANALYSIS_SOURCES})
add_library(PowderTwin::analysis ALIAS powdertwin_analysis)
set_target_properties(powdertwin_analysis PROPERTIES EXPORT_NAME analysis OUTPUT_NAME powdertwin-analysis)
target_include_directories(powdertwin_analysis PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/powdertwin>)
target_include_directories(powdertwin_analysis SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(powdertwin_analysis
  PUBLIC powdertwin_dem ${OpenCV_LIBS} GSL::gsl NLopt::nlopt nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE ZLIB::ZLIB $<BUILD_INTERFACE:powdertwin_warnings>)

install(TARGETS powdertwin_analysis EXPORT PowderTwinTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
powdertwin_install_headers(libanalysis)
