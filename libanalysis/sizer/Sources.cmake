# SPDX-License-Identifier: Apache-2.0
list(APPEND POWDERTWIN_ANALYSIS_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/SizerFile.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SizeDistribution.cpp)
