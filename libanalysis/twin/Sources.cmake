# SPDX-License-Identifier: Apache-2.0
list(APPEND POWDERTWIN_ANALYSIS_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/DrumTwin.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DrumTwinBatch.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Instrument.cpp
  ${CMAKE_CURRENT_LIST_DIR}/TrajectoryFilm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ParticleOverlaps.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ShearTwin.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ShearTwinExport.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ShearTwinMatch.cpp)
