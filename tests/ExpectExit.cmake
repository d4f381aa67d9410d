# SPDX-License-Identifier: Apache-2.0
# Runs PROGRAM with ARGS (a command line, split as a shell would) and fails unless it exits
# with EXPECT_CODE and its output (stdout and stderr) contains EXPECT_TEXT: a check of a
# program's refusal, message included.
separate_arguments(args UNIX_COMMAND "${ARGS}")
execute_process(COMMAND ${PROGRAM} ${args} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL EXPECT_CODE)
  message(FATAL_ERROR "${PROGRAM} exited ${code}, expected ${EXPECT_CODE}:\n${out}${err}")
endif()
string(FIND "${out}${err}" "${EXPECT_TEXT}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the output lacks \"${EXPECT_TEXT}\":\n${out}${err}")
endif()
