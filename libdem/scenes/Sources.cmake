# SPDX-License-Identifier: Apache-2.0
file(GLOB _dem_scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cpp)
list(APPEND POWDERTWIN_DEM_SOURCES ${_dem_scene_sources})
