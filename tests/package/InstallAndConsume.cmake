# SPDX-License-Identifier: Apache-2.0
# Installs the build tree into a scratch prefix, builds tests/package/consumer against it with
# find_package(PowderTwin), runs it and checks what it computed, all in a temporary folder of its
# own. -DBUILD_DIR=<build tree> -DCONSUMER=<consumer source>
include(${CMAKE_CURRENT_LIST_DIR}/../support/TestFolder.cmake)
test_folder_open(package)
set(WORK ${TEST_FOLDER})
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    test_folder_fail("failed (${rc}): ${ARGV}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix)
run(${CMAKE_COMMAND} -S ${CONSUMER} -B ${WORK}/build -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK}/build)
run(${WORK}/build/consumer)
message(STATUS "consumer printed: ${last_output}")
# Rayleigh time of the anchor particle (r = 1 mm, rho = 4700, E = 5 MPa, nu = 0.3): 1.678e-4 s.
if(NOT last_output MATCHES "slope 0\\.700000 cohesion 500\\.000 rayleigh 1\\.678e-04")
  test_folder_fail("the installed libraries computed something else: ${last_output}")
endif()
test_folder_close()
