# SPDX-License-Identifier: Apache-2.0
list(APPEND POWDERTWIN_ANALYSIS_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/FrameSource.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DrumGeometry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/BinaryMorphology.cpp
  ${CMAKE_CURRENT_LIST_DIR}/LightBlur.cpp
  ${CMAKE_CURRENT_LIST_DIR}/BedMask.cpp
  ${CMAKE_CURRENT_LIST_DIR}/BedMoments.cpp
  ${CMAKE_CURRENT_LIST_DIR}/BedOccupancy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/FreeSurface.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Avalanches.cpp
  ${CMAKE_CURRENT_LIST_DIR}/FroudeNumber.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DrumAnalysis.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DrumCircleMap.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DrumComparison.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DrumOverlay.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RecordingName.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DrumCamera.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ResidencePicture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ImageDifference.cpp
  ${CMAKE_CURRENT_LIST_DIR}/BedDrift.cpp
  ${CMAKE_CURRENT_LIST_DIR}/VideoFileWriter.cpp)
