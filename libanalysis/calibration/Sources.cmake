# SPDX-License-Identifier: Apache-2.0
list(APPEND POWDERTWIN_ANALYSIS_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/DrumFeatures.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DrumBeds.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DrumCondition.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CalibrationConfig.cpp
  ${CMAKE_CURRENT_LIST_DIR}/QuadraticModel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ShearCondition.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CalibrationProblem.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ObservationNoise.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Objective.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SimulationCache.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CandidateSimulation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CandidateDesign.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ResponseSurface.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SurfaceMinimiser.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ParameterSignatures.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ParameterIntervals.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CalibrationHistory.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CalibrationJson.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Calibration.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CalibrationRun.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Validation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CalibrationReport.cpp)
