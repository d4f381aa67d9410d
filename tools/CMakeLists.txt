# SPDX-License-Identifier: Apache-2.0
# The powdertwin command-line program: one binary, one source file per sub-command group.
file(GLOB POWDERTWIN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/powdertwin/*.cpp)
add_executable(powdertwin ${POWDERTWIN_CLI_SOURCES})
target_link_libraries(powdertwin PRIVATE powdertwin_analysis powdertwin_dem powdertwin_charts
                                         CLI11::CLI11 powdertwin_warnings)
install(TARGETS powdertwin RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Sample-data recipes (each writes part of data/; see data/README.md).
file(GLOB POWDERTWIN_RECIPES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/recipes/*.cpp)
foreach(_recipe IN LISTS POWDERTWIN_RECIPES)
  get_filename_component(_name ${_recipe} NAME_WE)
  add_executable(${_name} ${_recipe})
  target_link_libraries(${_name} PRIVATE powdertwin_analysis powdertwin_dem CLI11::CLI11 powdertwin_warnings)
endforeach()

if(POWDERTWIN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
