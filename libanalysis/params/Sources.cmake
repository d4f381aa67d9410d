# SPDX-License-Identifier: Apache-2.0
list(APPEND POWDERTWIN_ANALYSIS_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/ParameterSet.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ParameterSetJson.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ParameterNames.cpp
  ${CMAKE_CURRENT_LIST_DIR}/StartValues.cpp)
