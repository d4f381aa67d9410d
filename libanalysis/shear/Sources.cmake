# SPDX-License-Identifier: Apache-2.0
# Shear-test evaluation: export reader -> ShearSeries -> segmentation -> ShearPoints -> loci, circles, ffc.
file(GLOB _shear_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cpp)
list(APPEND POWDERTWIN_ANALYSIS_SOURCES ${_shear_sources})
