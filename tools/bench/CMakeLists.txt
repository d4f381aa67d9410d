# SPDX-License-Identifier: Apache-2.0
# Benchmarks print figures; they are not tests. Each bench_*.cpp is one Google Benchmark program.
find_package(benchmark REQUIRED)
file(GLOB POWDERTWIN_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(_bench IN LISTS POWDERTWIN_BENCHES)
  get_filename_component(_name ${_bench} NAME_WE)
  add_executable(${_name} ${_bench})
  target_link_libraries(${_name} PRIVATE powdertwin_analysis powdertwin_dem benchmark::benchmark powdertwin_warnings)
  target_compile_definitions(${_name} PRIVATE POWDERTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# The twin benchmark waits passively as the CLI does.
target_sources(bench_drum_twin PRIVATE ${PROJECT_SOURCE_DIR}/tools/powdertwin/OpenMpWaitPolicy.cpp)

# The drum twin against LIGGGHTS at full length (tools/bench/drum_twin_vs_liggghts.sh); it shares
# the reference tests' LIGGGHTS runner and cases.
add_executable(drum_twin_vs_liggghts drum_twin_vs_liggghts.cpp
               ${PROJECT_SOURCE_DIR}/tests/reference/DrumReferenceCase.cpp
               ${PROJECT_SOURCE_DIR}/tests/reference/LiggghtsRun.cpp)
target_link_libraries(drum_twin_vs_liggghts PRIVATE powdertwin_analysis powdertwin_dem powdertwin_warnings)
target_compile_definitions(drum_twin_vs_liggghts PRIVATE POWDERTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The loop's own bias on footage drawn from an engine's dump (docs/diagnosis.md).
add_executable(drum_loop_bias drum_loop_bias.cpp)
target_link_libraries(drum_loop_bias PRIVATE powdertwin_analysis powdertwin_dem powdertwin_warnings)
