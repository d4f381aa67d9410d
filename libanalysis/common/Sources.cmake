# SPDX-License-Identifier: Apache-2.0
list(APPEND POWDERTWIN_ANALYSIS_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/InputError.cpp
  ${CMAKE_CURRENT_LIST_DIR}/TextDecoding.cpp
  ${CMAKE_CURRENT_LIST_DIR}/TextLines.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DelimitedFields.cpp
  ${CMAKE_CURRENT_LIST_DIR}/NumberParsing.cpp
  ${CMAKE_CURRENT_LIST_DIR}/TextFile.cpp
  ${CMAKE_CURRENT_LIST_DIR}/TextPosition.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Units.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Figures.cpp
  ${CMAKE_CURRENT_LIST_DIR}/JsonFields.cpp
  ${CMAKE_CURRENT_LIST_DIR}/WorkerPool.cpp)
