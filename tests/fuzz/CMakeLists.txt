# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets (clang only): configure a separate build with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DPOWDERTWIN_BUILD_FUZZERS=ON
#   cmake --build build-fuzz --target fuzz_shear_export
# The sources under test are compiled into the target with the sanitizers and the fuzzer's
# coverage instrumentation; nothing else of the project is rebuilt.
set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
# One translation unit per source: each target compiles its own pick of the library's sources,
# and those are batched differently from the library's own unity build.
set(CMAKE_UNITY_BUILD OFF)
set(_shear_reader_sources
  ${PROJECT_SOURCE_DIR}/libanalysis/common/DelimitedFields.cpp
  ${PROJECT_SOURCE_DIR}/libanalysis/common/InputError.cpp
  ${PROJECT_SOURCE_DIR}/libanalysis/common/NumberParsing.cpp
  ${PROJECT_SOURCE_DIR}/libanalysis/common/TextDecoding.cpp
  ${PROJECT_SOURCE_DIR}/libanalysis/common/TextFile.cpp
  ${PROJECT_SOURCE_DIR}/libanalysis/common/TextLines.cpp
  ${PROJECT_SOURCE_DIR}/libanalysis/common/TextPosition.cpp)
file(GLOB _shear_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/libanalysis/shear/*.cpp)
add_executable(fuzz_shear_export ShearExportFuzzer.cpp ${_shear_reader_sources} ${_shear_sources})
target_include_directories(fuzz_shear_export PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fuzz_shear_export PRIVATE ${_fuzz_flags})
target_link_options(fuzz_shear_export PRIVATE ${_fuzz_flags})
target_link_libraries(fuzz_shear_export PRIVATE GSL::gsl)
# The committed corpus runs once through the target (no mutation) as a regression test.
# It runs in a temporary folder of its own (what the targets write goes there), as every test.
function(powdertwin_fuzz_corpus_test target)
  add_test(NAME fuzz.${target}_corpus
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:fuzz_${target}>
                   "-DARGS=-runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}" -DEXPECT_CODE=0 -DEXPECT_TEXT=
                   -P ${PROJECT_SOURCE_DIR}/tests/ExpectExit.cmake)
endfunction()
powdertwin_fuzz_corpus_test(shear_export)
set_tests_properties(fuzz.shear_export_corpus PROPERTIES LABELS fuzz)

# Other engines' output (sim import): the dump reader and the shear deck's record.
foreach(_target engine_dump shear_record)
  set(_sources ${PROJECT_SOURCE_DIR}/libanalysis/common/InputError.cpp)
  if(_target STREQUAL engine_dump)
    list(APPEND _sources ${PROJECT_SOURCE_DIR}/libanalysis/export/EngineDump.cpp)
  else()
    list(APPEND _sources ${PROJECT_SOURCE_DIR}/libanalysis/export/EngineShearRecord.cpp
                         ${PROJECT_SOURCE_DIR}/libanalysis/shear/ShearSeries.cpp)
  endif()
  add_executable(fuzz_${_target} EngineOutputFuzzer.cpp ${_sources})
  target_include_directories(fuzz_${_target} PRIVATE ${PROJECT_SOURCE_DIR})
  if(_target STREQUAL shear_record)
    target_compile_definitions(fuzz_${_target} PRIVATE POWDERTWIN_FUZZ_SHEAR_RECORD)
  endif()
  target_compile_options(fuzz_${_target} PRIVATE ${_fuzz_flags})
  target_link_options(fuzz_${_target} PRIVATE ${_fuzz_flags})
  target_link_libraries(fuzz_${_target} PRIVATE Eigen3::Eigen ZLIB::ZLIB)
  powdertwin_fuzz_corpus_test(${_target})
  set_tests_properties(fuzz.${_target}_corpus PROPERTIES LABELS fuzz)
endforeach()

# The readers of our own formats, linked against the libraries (instrumented in a fuzz build):
# parameter sets, calibration/diagnosis configs, STL meshes, DEM checkpoints, project files.
function(powdertwin_fuzz_target name source)
  add_executable(fuzz_${name} ${source} ${ARGN})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  powdertwin_fuzz_corpus_test(${name})
  set_tests_properties(fuzz.${name}_corpus PROPERTIES LABELS fuzz)
endfunction()
powdertwin_fuzz_target(parameter_set ParameterSetFuzzer.cpp)
target_link_libraries(fuzz_parameter_set PRIVATE PowderTwin::analysis)
powdertwin_fuzz_target(calibration_config CalibrationConfigFuzzer.cpp)
target_link_libraries(fuzz_calibration_config PRIVATE PowderTwin::analysis)
powdertwin_fuzz_target(stl StlFuzzer.cpp)
target_link_libraries(fuzz_stl PRIVATE PowderTwin::dem)
powdertwin_fuzz_target(checkpoint CheckpointFuzzer.cpp)
target_link_libraries(fuzz_checkpoint PRIVATE PowderTwin::dem)
powdertwin_fuzz_target(project_file ProjectFileFuzzer.cpp ${PROJECT_SOURCE_DIR}/gui/app/ProjectFile.cpp)
target_link_libraries(fuzz_project_file PRIVATE PowderTwin::analysis Qt6::Core)
