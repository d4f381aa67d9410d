# SPDX-License-Identifier: Apache-2.0
# Warnings on for the project's own targets; third-party headers come in as SYSTEM
# (imported targets), so only our code is judged. POWDERTWIN_WERROR turns them into errors.
add_library(powdertwin_warnings INTERFACE)
target_compile_options(powdertwin_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                  -Wcast-align -Woverloaded-virtual -Wformat=2>)
option(POWDERTWIN_WERROR "Treat warnings as errors" OFF)
if(POWDERTWIN_WERROR)
  target_compile_options(powdertwin_warnings INTERFACE -Werror)
endif()
install(TARGETS powdertwin_warnings EXPORT PowderTwinTargets)
