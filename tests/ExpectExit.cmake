# SPDX-License-Identifier: Apache-2.0
# Runs PROGRAM with ARGS (a command line, split as a shell would) and fails unless it exits
# with EXPECT_CODE and its output (stdout and stderr) contains EXPECT_TEXT: a check of a
# program's refusal, message included. The program runs with a temporary folder of its own.
include(${CMAKE_CURRENT_LIST_DIR}/support/TestFolder.cmake)
get_filename_component(_program ${PROGRAM} NAME)
test_folder_open(${_program})
separate_arguments(args UNIX_COMMAND "${ARGS}")
execute_process(COMMAND ${PROGRAM} ${args} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL EXPECT_CODE)
  test_folder_fail("${PROGRAM} exited ${code}, expected ${EXPECT_CODE}:\n${out}${err}")
endif()
string(FIND "${out}${err}" "${EXPECT_TEXT}" at)
if(at EQUAL -1)
  test_folder_fail("the output lacks \"${EXPECT_TEXT}\":\n${out}${err}")
endif()
test_folder_close()
