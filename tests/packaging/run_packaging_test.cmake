# Proves the package works for a consumer two ways:
#  1. configure inhand alone, install it into a temporary prefix, then build and
#     run a consumer project that calls find_package(inhand CONFIG REQUIRED);
#  2. build and run a consumer that pulls inhand in with add_subdirectory (and
#     checks that inhand's tests/examples/benchmarks stay off there).
# Usage: cmake -DINHAND_SOURCE_DIR=... -DWORK_DIR=... [-DCMAKE_CXX_COMPILER=...] -P run_packaging_test.cmake

foreach(var INHAND_SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_packaging_test.cmake: pass -D${var}=...")
  endif()
endforeach()

set(compiler_arg)
if(DEFINED CMAKE_CXX_COMPILER)
  set(compiler_arg -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
endif()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "packaging test: ${what} failed (${rc})\n${out}\n${err}")
  endif()
  message(STATUS "packaging test: ${what}: ok")
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(consumer_src ${INHAND_SOURCE_DIR}/tests/packaging/consumer)

# 1. install, then find_package
run_step("configure inhand" ${CMAKE_COMMAND} -S ${INHAND_SOURCE_DIR} -B ${WORK_DIR}/inhand-build
  ${compiler_arg} -DINHAND_BUILD_TESTS=OFF -DINHAND_BUILD_EXAMPLES=OFF -DINHAND_BUILD_BENCHMARKS=OFF
  -DINHAND_INSTALL=ON -DCMAKE_INSTALL_PREFIX=${prefix})
run_step("install inhand" ${CMAKE_COMMAND} --install ${WORK_DIR}/inhand-build)
if(NOT EXISTS ${prefix}/include/inhand/inhand.hpp)
  message(FATAL_ERROR "packaging test: headers were not installed")
endif()
run_step("configure find_package consumer" ${CMAKE_COMMAND} -S ${consumer_src} -B ${WORK_DIR}/consumer-build
  ${compiler_arg} -DCMAKE_PREFIX_PATH=${prefix} -DINHAND_CONSUMER_MODE=find_package)
run_step("build find_package consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer-build)
run_step("run find_package consumer" ${WORK_DIR}/consumer-build/inhand_consumer)

# 2. add_subdirectory
run_step("configure add_subdirectory consumer" ${CMAKE_COMMAND} -S ${consumer_src} -B ${WORK_DIR}/subdir-build
  ${compiler_arg} -DINHAND_CONSUMER_MODE=add_subdirectory -DINHAND_SOURCE_DIR=${INHAND_SOURCE_DIR})
run_step("build add_subdirectory consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/subdir-build)
run_step("run add_subdirectory consumer" ${WORK_DIR}/subdir-build/inhand_consumer)
