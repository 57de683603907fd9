# The fuzz target on HierarchicalController::step() (fuzz_step.cpp), two ways:
#  - included from tests/ (inhand's build, any compiler): fuzz_step_replay runs
#    every corpus input once (test fuzz.replay_corpus; with the "sanitize"
#    preset under ASan + UBSan), and the test fuzz.libfuzzer_corpus builds the
#    libFuzzer binary with clang and replays the corpus through it;
#  - as a project of its own, configured with clang++ (scripts/run_fuzzer.sh,
#    run_libfuzzer_replay.cmake): the libFuzzer binary fuzz_step, with ASan + UBSan.
cmake_minimum_required(VERSION 3.16)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(inhand_fuzz LANGUAGES CXX)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "the libFuzzer target needs clang++ (got ${CMAKE_CXX_COMPILER_ID}); configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_executable(fuzz_step fuzz_step.cpp)
  target_include_directories(fuzz_step PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
  target_link_libraries(fuzz_step PRIVATE Eigen3::Eigen)
  target_compile_features(fuzz_step PRIVATE cxx_std_17)
  target_compile_options(fuzz_step PRIVATE ${_fuzz_flags} -O1 -g -UNDEBUG -Wall -Wextra -Wpedantic -Werror)
  target_link_options(fuzz_step PRIVATE ${_fuzz_flags})
  return()
endif()

add_executable(fuzz_step_replay fuzz_step.cpp replay_main.cpp)
target_link_libraries(fuzz_step_replay PRIVATE inhand_dev_flags)
target_compile_options(fuzz_step_replay PRIVATE -UNDEBUG)
add_test(NAME fuzz.replay_corpus COMMAND fuzz_step_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(fuzz.replay_corpus PROPERTIES LABELS fuzz TIMEOUT 300)

# The libFuzzer build itself (clang from Debian's clang + libclang-rt-14-dev,
# installed by scripts/setup.sh). Label "libfuzzer" only, so that the
# sanitizer preset (labels unit|fuzz) does not build it a second time.
find_program(INHAND_CLANGXX NAMES clang++ clang++-14)
add_test(NAME fuzz.libfuzzer_corpus
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/libfuzzer
    -DCLANGXX=${INHAND_CLANGXX}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_libfuzzer_replay.cmake)
# COST: ctest -j starts the longest test (~200 s: a clang build) first, beside the others.
set_tests_properties(fuzz.libfuzzer_corpus PROPERTIES LABELS libfuzzer TIMEOUT 900 COST 1000)
