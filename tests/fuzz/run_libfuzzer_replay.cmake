# Builds the libFuzzer target with clang (ASan + UBSan) and runs every corpus
# input through it once. Fails when clang is missing: the test is never skipped.
# Usage: cmake -DSOURCE_DIR=tests/fuzz -DWORK_DIR=... -DCLANGXX=/usr/bin/clang++ -P run_libfuzzer_replay.cmake
if(NOT CLANGXX OR NOT EXISTS "${CLANGXX}")
  message(FATAL_ERROR "fuzz.libfuzzer_corpus: clang++ not found (scripts/setup.sh installs clang and libclang-rt-14-dev)")
endif()
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "fuzz.libfuzzer_corpus: ${what} failed (${rc})\n${out}\n${err}")
  endif()
  message(STATUS "fuzz.libfuzzer_corpus: ${what}: ok\n${err}")
endfunction()
step("configure" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR} -DCMAKE_CXX_COMPILER=${CLANGXX} -DCMAKE_BUILD_TYPE=)
step("build" ${CMAKE_COMMAND} --build ${WORK_DIR})
file(GLOB inputs ${SOURCE_DIR}/corpus/*)
list(LENGTH inputs n)
if(n EQUAL 0)
  message(FATAL_ERROR "fuzz.libfuzzer_corpus: the corpus ${SOURCE_DIR}/corpus is empty")
endif()
# libFuzzer runs each file argument once (no mutation) and fails on a crash.
step("replay ${n} inputs" ${WORK_DIR}/fuzz_step ${inputs})
