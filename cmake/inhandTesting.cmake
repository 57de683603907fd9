# inhand_add_test(name [LABEL label] sources...): one GoogleTest program of
# inhand's own, its tests discovered into ctest with the label (default unit).
# Every such program: warnings as errors, Eigen/inhand assertions on even in
# Release (-UNDEBUG), matrices initialised with NaN so that a read of an
# unwritten coefficient shows up, and tests/support on the include path.
# Used by tests/ and sim/tests/.
function(inhand_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE inhand_dev_flags GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_options(${name} PRIVATE -UNDEBUG)
  target_compile_definitions(${name} PRIVATE EIGEN_INITIALIZE_MATRICES_BY_NAN)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${ARG_LABEL})
endfunction()
