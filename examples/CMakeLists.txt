add_executable(01_kinematics 01_kinematics.cpp)
target_link_libraries(01_kinematics PRIVATE inhand_dev_flags)

if(INHAND_BUILD_TESTS)
  add_test(NAME example.01_kinematics COMMAND 01_kinematics)
  set_tests_properties(example.01_kinematics PROPERTIES LABELS example
    PASS_REGULAR_EXPRESSION "FF +tip")
endif()
