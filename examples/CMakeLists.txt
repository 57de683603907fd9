# The numbered tutorials (docs/README.md, "Tutorials"): each is a short program
# with a comment header saying what it teaches, built with warnings as errors
# (inhand_dev_flags) and run by ctest (label `example`); a tutorial exits
# non-zero when something it demonstrates does not hold, so its test fails.

# --- 01-04: the library alone (Eigen only) -------------------------------------
add_executable(01_kinematics 01_kinematics.cpp)
target_link_libraries(01_kinematics PRIVATE inhand_dev_flags)

add_executable(02_wdls_finger 02_wdls_finger.cpp)
target_link_libraries(02_wdls_finger PRIVATE inhand_dev_flags)

add_executable(03_force_balancers 03_force_balancers.cpp)
target_link_libraries(03_force_balancers PRIVATE inhand_dev_flags)

add_executable(04_controller_step 04_controller_step.cpp)
target_link_libraries(04_controller_step PRIVATE inhand_dev_flags)

if(INHAND_BUILD_TESTS)
  # Pass = exit code 0 (no PASS_REGULAR_EXPRESSION: ctest would ignore the exit code).
  foreach(_tutorial 01_kinematics 02_wdls_finger 03_force_balancers 04_controller_step)
    add_test(NAME example.${_tutorial} COMMAND ${_tutorial})
    set_tests_properties(example.${_tutorial} PROPERTIES LABELS example TIMEOUT 60)
  endforeach()
endif()

# --- 05: loading a hand from URDF (needs urdfdom: only with the inhand_urdf target)
if(TARGET inhand_urdf)
  add_executable(05_urdf_hand 05_urdf_hand.cpp)
  target_link_libraries(05_urdf_hand PRIVATE inhand_dev_flags inhand::urdf)
  if(INHAND_BUILD_TESTS)
    add_test(NAME example.05_urdf_hand COMMAND 05_urdf_hand)
    set_tests_properties(example.05_urdf_hand PROPERTIES LABELS example TIMEOUT 60)
  endif()
endif()

# --- 06: the simulator (inhand::sim: only with INHAND_BUILD_SIM) ------------------
# The paper's experiment and the campaign are applications: apps/.
if(TARGET inhand_sim)
  add_executable(06_grasp_hold 06_grasp_hold.cpp)
  target_link_libraries(06_grasp_hold PRIVATE inhand::sim)
  if(INHAND_BUILD_TESTS)
    add_test(NAME example.06_grasp_hold COMMAND 06_grasp_hold --object sphere --hold 0.5
             --csv ${CMAKE_CURRENT_BINARY_DIR}/06_grasp_hold.csv)
    set_tests_properties(example.06_grasp_hold PROPERTIES LABELS example
      PASS_REGULAR_EXPRESSION "held \\(< 2 mm\\)")
    add_test(NAME example.06_grasp_hold_bad_argument COMMAND 06_grasp_hold --object teapot)
    set_tests_properties(example.06_grasp_hold_bad_argument PROPERTIES LABELS example WILL_FAIL TRUE)
  endif()
endif()
