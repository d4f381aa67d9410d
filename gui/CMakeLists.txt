# SPDX-License-Identifier: Apache-2.0
# gui/charts: the one chart path (Qt Charts). The desktop application draws these charts in
# widgets; the CLI renders the same charts offscreen to PNG/SVG.
# gui/app: the desktop application powdertwin-gui.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

file(GLOB POWDERTWIN_CHART_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/charts/*.cpp)
add_library(powdertwin_charts ${POWDERTWIN_CHART_SOURCES})
target_include_directories(powdertwin_charts PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(powdertwin_charts
  PUBLIC powdertwin_analysis Qt6::Core Qt6::Gui Qt6::Widgets Qt6::Charts Qt6::Svg
  PRIVATE powdertwin_warnings)

file(GLOB POWDERTWIN_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
list(FILTER POWDERTWIN_GUI_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
# Everything but main() is a library so the GUI tests drive the very same widgets.
add_library(powdertwin_gui_app STATIC ${POWDERTWIN_GUI_SOURCES})
target_include_directories(powdertwin_gui_app PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(powdertwin_gui_app
  PUBLIC powdertwin_charts powdertwin_analysis powdertwin_dem Qt6::Widgets Qt6::Charts Qt6::Svg Qt6::Concurrent
  PRIVATE powdertwin_warnings)

add_executable(powdertwin-gui app/main.cpp)
target_link_libraries(powdertwin-gui PRIVATE powdertwin_gui_app powdertwin_warnings)
install(TARGETS powdertwin-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
