# SPDX-License-Identifier: Apache-2.0
# Installs the two libraries with their headers and an exported CMake package, so that
#   find_package(PowderTwin REQUIRED)
#   target_link_libraries(app PRIVATE PowderTwin::dem PowderTwin::analysis)
# works from another project.
include(CMakePackageConfigHelpers)

set(POWDERTWIN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/PowderTwin)
install(EXPORT PowderTwinTargets
        NAMESPACE PowderTwin::
        DESTINATION ${POWDERTWIN_CMAKE_DIR})
configure_package_config_file(cmake/PowderTwinConfig.cmake.in
        ${PROJECT_BINARY_DIR}/PowderTwinConfig.cmake
        INSTALL_DESTINATION ${POWDERTWIN_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/PowderTwinConfigVersion.cmake
        VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/PowderTwinConfig.cmake
              ${PROJECT_BINARY_DIR}/PowderTwinConfigVersion.cmake
        DESTINATION ${POWDERTWIN_CMAKE_DIR})
install(FILES ${PROJECT_BINARY_DIR}/generated/powdertwin/Version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/powdertwin/powdertwin)

# Installs the headers of a library folder (keeping sub-folders) under include/powdertwin/<folder>.
function(powdertwin_install_headers folder)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/powdertwin
          FILES_MATCHING PATTERN "*.h")
endfunction()
