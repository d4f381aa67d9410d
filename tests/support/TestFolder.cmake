# SPDX-License-Identifier: Apache-2.0
# For the tests that ctest runs as CMake scripts (cmake -P): what tests/support/TestFolder.h does
# for the GoogleTest programs. test_folder_open(NAME) makes a folder with a unique name in the
# system's temporary folder, sets TEST_FOLDER to it and points TMPDIR of what the script runs
# there; test_folder_close() removes it; test_folder_fail(MESSAGE) keeps it and fails, naming it.
macro(test_folder_open name)
  set(_base "$ENV{TMPDIR}")
  if(_base STREQUAL "")
    set(_base /tmp)
  endif()
  execute_process(COMMAND mktemp -d "${_base}/powdertwin-${name}-XXXXXX"
                  RESULT_VARIABLE _rc OUTPUT_VARIABLE TEST_FOLDER ERROR_VARIABLE _err OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "cannot make a folder for the test in ${_base}: ${_err}")
  endif()
  set(ENV{TMPDIR} "${TEST_FOLDER}")
endmacro()

macro(test_folder_close)
  file(REMOVE_RECURSE "${TEST_FOLDER}")
endmacro()

macro(test_folder_fail text)
  message(FATAL_ERROR "${text}\n(the test's files are kept in ${TEST_FOLDER})")
endmacro()
