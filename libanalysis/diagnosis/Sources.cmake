# SPDX-License-Identifier: Apache-2.0
list(APPEND POWDERTWIN_ANALYSIS_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/EffectLibrary.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DecisionRule.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ModelDiscrepancy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/NoiseModel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Diagnosis.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DiagnosisRun.cpp)
