# SPDX-License-Identifier: Apache-2.0
list(APPEND POWDERTWIN_ANALYSIS_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/Backend.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DrumDeck.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DrumDumpAnalysis.cpp
  ${CMAKE_CURRENT_LIST_DIR}/EngineDeck.cpp
  ${CMAKE_CURRENT_LIST_DIR}/EngineDump.cpp
  ${CMAKE_CURRENT_LIST_DIR}/EngineRun.cpp
  ${CMAKE_CURRENT_LIST_DIR}/EngineShearRecord.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ExportRecord.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ShearCellDeck.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SlurmJob.cpp)
