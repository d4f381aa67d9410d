# SPDX-License-Identifier: Apache-2.0
# One GoogleTest program per folder: every *.cpp in it joins that folder's suite.
include(GoogleTest)

# The main of every test program: each program writes into a temporary folder of its own (TMPDIR
# for the tests and what they start), each test into its own folder in it (support/TestFolder.h).
add_library(powdertwin_test_main STATIC support/TestFolder.cpp support/TestMain.cpp)
target_link_libraries(powdertwin_test_main PUBLIC GTest::gtest PRIVATE powdertwin_warnings)
target_include_directories(powdertwin_test_main PUBLIC ${PROJECT_SOURCE_DIR})

# powdertwin_test_suite(<name> <folder> [ONE_PROCESS | NO_TESTS] [LIBS libs...] [ENV vars...])
# ONE_PROCESS: the suite runs as a single ctest test (for suites whose tests share an expensive
# set-up, such as a reference-engine run), instead of one ctest test per GoogleTest test.
# NO_TESTS: only the program is built; the caller adds its ctest tests (e.g. with fixtures).
# SHARED_RUN <name> <gtest filter>: the tests the filter names share one expensive run (a static
# in the test file) and run as one ctest test, suite.<name>, so the run is made once, not once per
# test process; the other tests are discovered one by one as usual.
function(powdertwin_test_suite name folder)
  cmake_parse_arguments(ARG "ONE_PROCESS;NO_TESTS" "" "LIBS;ENV;SHARED_RUN" ${ARGN})
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT _sources)
    return()
  endif()
  add_executable(test_${name} ${_sources})
  target_link_libraries(test_${name} PRIVATE ${ARG_LIBS} powdertwin_test_main GTest::gmock powdertwin_warnings)
  target_compile_definitions(test_${name} PRIVATE
    POWDERTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    POWDERTWIN_BINARY_DIR="${PROJECT_BINARY_DIR}"
    POWDERTWIN_CLI="$<TARGET_FILE:powdertwin>")
  # An empty ENVIRONMENT value would shift the property list, so it is only set when given.
  set(_properties LABELS ${name})
  if(ARG_ENV)
    list(APPEND _properties ENVIRONMENT "${ARG_ENV}")
  endif()
  if(ARG_NO_TESTS)
    return()
  elseif(ARG_ONE_PROCESS)
    add_test(NAME ${name} COMMAND test_${name})
    # A high cost makes ctest start it first, so it runs beside the many short tests.
    set_tests_properties(${name} PROPERTIES ${_properties} TIMEOUT 1200 COST 10000)
  else()
    set(_filter)
    if(ARG_SHARED_RUN)
      list(GET ARG_SHARED_RUN 0 _shared_name)
      list(GET ARG_SHARED_RUN 1 _shared_filter)
      add_test(NAME ${name}.${_shared_name} COMMAND test_${name} --gtest_filter=${_shared_filter})
      set_tests_properties(${name}.${_shared_name} PROPERTIES ${_properties} TIMEOUT 1200 COST 5000)
      set(_filter TEST_FILTER "-${_shared_filter}")
    endif()
    gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 120 ${_filter} PROPERTIES ${_properties})
  endif()
endfunction()

powdertwin_test_suite(dem libdem LIBS powdertwin_dem)
powdertwin_test_suite(common libanalysis/common LIBS powdertwin_analysis)
powdertwin_test_suite(shear libanalysis/shear LIBS powdertwin_analysis)
powdertwin_test_suite(drum libanalysis/drum LIBS powdertwin_analysis)
powdertwin_test_suite(params libanalysis/params LIBS powdertwin_analysis)
powdertwin_test_suite(sizer libanalysis/sizer LIBS powdertwin_analysis)
# Three shear-twin tests read one small cell's run.
powdertwin_test_suite(twin libanalysis/twin LIBS powdertwin_analysis SHARED_RUN ShearTwin.SmallCellRun
  "ShearTwin.ServoHoldsTheLoadAndPreshearsReachSteadyFlow:ShearTwin.TheMeasurementsEvaluationFindsEveryShearPoint:ShearTwin.ExportReadsBackToTheSamePoints")
powdertwin_test_suite(export libanalysis/export LIBS powdertwin_analysis ZLIB::ZLIB)
powdertwin_test_suite(calibration libanalysis/calibration LIBS powdertwin_analysis)
powdertwin_test_suite(diagnosis libanalysis/diagnosis LIBS powdertwin_analysis)
powdertwin_test_suite(cli tools LIBS powdertwin_analysis)
# The closed loop on the bundled LIGGGHTS-made sets: one ctest test per GoogleTest test, run side
# by side with the others (each diagnosis runs two simulations at a time). CI runs the control
# (about 200 CPU-s); every other carries the label `long` as well (a set with an effect takes
# about 750 CPU-s): `tools/run test` leaves them out so that CI keeps its 30 minutes, `tools/run
# test --all` runs them.
powdertwin_test_suite(loop loop NO_TESTS LIBS powdertwin_analysis)
foreach(_case NamesTheMissingEffectAndCutsTheError NamesNoEffectOnTheControl NamesNoEffectOnTheControlOfAnotherSeed
              NamesTheMissingEffectOnAnotherSeed NamesAirDragOnTheSetWithDrag NamesBothEffectsOnTheSetWithTwo
              BlamesNeitherCohesionNorRollingForAFillOff NamesNothingWronglyOutsideTheLibrary
              KeepsTheVerdictFromAStartFrictionOff KeepsTheControlFromAStartFrictionOff)
  set(_labels loop)
  if(NOT _case STREQUAL "NamesNoEffectOnTheControl")
    set(_labels loop long)
  endif()
  add_test(NAME loop.${_case} COMMAND test_loop --gtest_filter=DiagnosisOnBundledSets.${_case})
  set_tests_properties(loop.${_case} PROPERTIES LABELS "${_labels}" TIMEOUT 3600 COST 30000
                       ENVIRONMENT "OMP_WAIT_POLICY=passive")
endforeach()
# The starting model on the independently drawn control lab-i: within the noise band (26 CPU-s,
# two simulations at a time; lab-j is outside the band, docs/diagnosis.md).
foreach(_case DarkGlossyBedWithVignetting)
  add_test(NAME loop.StartModel.${_case} COMMAND test_loop --gtest_filter=StartModelOnIndependentControls.${_case})
  set_tests_properties(loop.StartModel.${_case} PROPERTIES LABELS loop TIMEOUT 1200 COST 3000
                       ENVIRONMENT "OMP_WAIT_POLICY=passive")
endforeach()
powdertwin_test_suite(gui gui LIBS powdertwin_gui_app Qt6::Test
                      ENV "QT_QPA_PLATFORM=offscreen")  # screenshots go to build/screenshots
# The desktop program refuses a view that does not exist (exit 2, the views named).
add_test(NAME gui.UnknownTabIsRefused
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:powdertwin-gui> "-DARGS=--tab nosuch"
                 -DEXPECT_CODE=2 "-DEXPECT_TEXT=--tab nosuch: no such view (the views are: shear, drum, simulation, compare, calibration, diagnosis, parameters)"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake)
set_tests_properties(gui.UnknownTabIsRefused PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
add_test(NAME gui.UnknownInstrumentIsRefused
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:powdertwin-gui> "-DARGS=--instrument nosuch"
                 -DEXPECT_CODE=2 "-DEXPECT_TEXT=--instrument nosuch: no such instrument (the instruments are: paper-drum, granudrum)"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake)
set_tests_properties(gui.UnknownInstrumentIsRefused PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
# --screenshot renders each view with the files given (exit 0 and "wrote" only when no error
# dialog came up): the two Compare pages, the Parameters tab with a bundled set, a GranuDrum
# photograph in the Drum tab and against another on the Compare tab (the GranuDrum chosen), and
# every tab as it opens (each says what to open and how).
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/screenshots)
set(_shots
    "compare_shear|--tab compare ${PROJECT_SOURCE_DIR}/data/shear/nmc622-old_04kPa_r1.txt ${PROJECT_SOURCE_DIR}/data/shear/nmc622-old_04kPa_r2.txt"
    "compare_drum|--tab compare ${PROJECT_SOURCE_DIR}/data/drum/lab-c_44rpm.mp4 ${PROJECT_SOURCE_DIR}/data/drum/sim-lab_44rpm.mp4"
    "parameters|--tab parameters ${PROJECT_SOURCE_DIR}/data/params/nmc622-old_004kPa.json"
    "drum_photograph|--tab drum --instrument granudrum ${PROJECT_SOURCE_DIR}/data/granudrum/gd_nature_45rpm_averaged.bmp"
    "compare_photograph|--tab compare --instrument granudrum ${PROJECT_SOURCE_DIR}/data/granudrum/gd_nature_45rpm_averaged.bmp ${PROJECT_SOURCE_DIR}/data/granudrum/gd_nature_10rpm_averaged.bmp"
    "empty_shear|--tab shear"
    "empty_drum|--tab drum"
    "empty_simulation|--tab simulation"
    "empty_compare|--tab compare"
    "empty_parameters|--tab parameters"
    "calibration|--tab calibration"
    "diagnosis|--tab diagnosis")
foreach(_shot IN LISTS _shots)
  string(REPLACE "|" ";" _parts "${_shot}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _args)
  set(_png ${PROJECT_BINARY_DIR}/screenshots/cli_${_name}.png)
  add_test(NAME gui.ScreenshotOf_${_name}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:powdertwin-gui> "-DARGS=--screenshot ${_png} ${_args}"
                   -DEXPECT_CODE=0 "-DEXPECT_TEXT=wrote ${_png}" -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake)
  set_tests_properties(gui.ScreenshotOf_${_name} PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endforeach()
# Cross-checks against the reference engines (LIGGGHTS, LAMMPS) run inside the tests. LIGGGHTS
# settles one bed first (a ctest fixture); each case that turns it is a test process of its own,
# so ctest runs them side by side (each engine on one thread). A high cost starts them early.
powdertwin_test_suite(reference reference NO_TESTS LIBS powdertwin_analysis)
add_test(NAME reference.LiggghtsBed.Settle COMMAND test_reference --gtest_filter=LiggghtsBed.Settle)
set_tests_properties(reference.LiggghtsBed.Settle PROPERTIES
                     LABELS reference FIXTURES_SETUP liggghts_bed TIMEOUT 900 COST 20000)
foreach(_case SettledPackingAndCoordinationAgreeWithin2Percent At44Rpm At98Rpm At132Rpm
              WithRollingResistance WithAirDrag At98RpmWithTheTwinsTimeStep)
  add_test(NAME reference.DrumVsLiggghts.${_case} COMMAND test_reference --gtest_filter=DrumVsLiggghts.${_case})
  set_tests_properties(reference.DrumVsLiggghts.${_case} PROPERTIES
                       LABELS reference FIXTURES_REQUIRED liggghts_bed TIMEOUT 1800 COST 10000)
endforeach()
# Every other test of the suite (none needs the bed), in one process.
# The plain and the rolling-resistance case as two test processes, so that ctest -j2 runs them side by side.
add_test(NAME reference.ShearCellVsLiggghts COMMAND test_reference --gtest_filter=ShearCellVsLiggghts.SteadyPreshearStressAgrees)
set_tests_properties(reference.ShearCellVsLiggghts PROPERTIES LABELS reference TIMEOUT 1200 COST 15000)
add_test(NAME reference.ShearCellVsLiggghts.Rolling
         COMMAND test_reference --gtest_filter=ShearCellVsLiggghts.SteadyPreshearStressAgreesWithRollingResistance)
set_tests_properties(reference.ShearCellVsLiggghts.Rolling PROPERTIES LABELS reference TIMEOUT 1200 COST 15000)
add_test(NAME reference.ExportedDeck COMMAND test_reference --gtest_filter=ExportedDeck.*)
set_tests_properties(reference.ExportedDeck PROPERTIES LABELS reference TIMEOUT 1200 COST 15000)
add_test(NAME reference.SlurmBackend COMMAND test_reference --gtest_filter=SlurmBackend.*)
set_tests_properties(reference.SlurmBackend PROPERTIES LABELS reference TIMEOUT 600 COST 5000)
add_test(NAME reference.others COMMAND test_reference --gtest_filter=-LiggghtsBed.*:DrumVsLiggghts.*:ShearCellVsLiggghts.*:ExportedDeck.*:SlurmBackend.*)
set_tests_properties(reference.others PROPERTIES LABELS reference TIMEOUT 1200 COST 10000)
# The installed package: another CMake project finds it and links both libraries.
add_test(NAME package.find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/package/consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package/InstallAndConsume.cmake)
set_tests_properties(package.find_package PROPERTIES LABELS package TIMEOUT 600)
# libFuzzer targets need clang (-fsanitize=fuzzer); see tests/fuzz/CMakeLists.txt.
if(POWDERTWIN_BUILD_FUZZERS)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_subdirectory(fuzz)
  else()
    message(WARNING "POWDERTWIN_BUILD_FUZZERS needs clang (CXX=clang++); the fuzz targets are not built")
  endif()
endif()
foreach(_suite test_cli test_reference)
  if(TARGET ${_suite})
    add_dependencies(${_suite} powdertwin)
  endif()
endforeach()
