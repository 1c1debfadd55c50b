# cmake -DBUILD_DIR= -DCONSUMER_SOURCE= -DWORK= -DGENERATOR= -DCXX= [-DLAUNCHER=] -P this file
# Installs BUILD_DIR into WORK/staged, moves it to WORK/prefix, checks that the programs,
# scenarios and messages are there and that an installed program runs, then builds and runs
# the consumer project against the moved prefix. Any failure stops with a FATAL_ERROR.
cmake_minimum_required(VERSION 3.22)

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}")
  endif()
  message(STATUS "${what}: ok")
endfunction()

file(REMOVE_RECURSE ${WORK})
run_step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/staged)
file(RENAME ${WORK}/staged ${WORK}/prefix)
set(prefix ${WORK}/prefix)

foreach(installed bin/cov-run bin/cov-merge bin/cov-launch bin/cov-analyze bin/cov-view bin/cov-sim
                  bin/cov-agent bin/cov-coordinator share/cov/scenarios/paper-sim1.ini
                  share/cov/lcmtypes/cov/tick_t.lcm include/cov/tick_t.hpp
                  include/cov/core/CoverageMap.h)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "not installed: ${installed}")
  endif()
endforeach()
run_step("installed cov-run --help" ${prefix}/bin/cov-run --help)

set(launcher)
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run_step("configure the consumer" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${WORK}/build
         -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix} ${launcher})
run_step("build the consumer" ${CMAKE_COMMAND} --build ${WORK}/build)
run_step("run the consumer" ${WORK}/build/cov_consumer ${prefix}/share/cov/scenarios/paper-sim1.ini)
