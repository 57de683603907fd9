add_executable(01_kinematics 01_kinematics.cpp)
target_link_libraries(01_kinematics PRIVATE inhand_dev_flags)

if(INHAND_BUILD_TESTS)
  add_test(NAME example.01_kinematics COMMAND 01_kinematics)
  set_tests_properties(example.01_kinematics PROPERTIES LABELS example
    PASS_REGULAR_EXPRESSION "FF +tip")
endif()

# --- the Simbody harness (a library the example programs and end-to-end tests link)
find_package(Simbody CONFIG REQUIRED)
add_library(inhand_sim STATIC harness/simulation.cpp harness/sensors.cpp harness/control_loop.cpp harness/grasp.cpp harness/experiment.cpp)
target_include_directories(inhand_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/harness)
target_include_directories(inhand_sim SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
target_link_libraries(inhand_sim PUBLIC inhand_dev_flags ${Simbody_LIBRARIES})

add_executable(02_grasp_hold 02_grasp_hold.cpp)
target_link_libraries(02_grasp_hold PRIVATE inhand_sim)
if(INHAND_BUILD_TESTS)
  add_test(NAME example.02_grasp_hold COMMAND 02_grasp_hold --object sphere --hold 0.5
           --csv ${CMAKE_CURRENT_BINARY_DIR}/02_grasp_hold.csv)
  set_tests_properties(example.02_grasp_hold PROPERTIES LABELS example
    PASS_REGULAR_EXPRESSION "held \\(< 2 mm\\)")
  add_test(NAME example.02_grasp_hold_bad_argument COMMAND 02_grasp_hold --object teapot)
  set_tests_properties(example.02_grasp_hold_bad_argument PROPERTIES LABELS example WILL_FAIL TRUE)
endif()

add_executable(03_paper_experiment 03_paper_experiment.cpp)
target_link_libraries(03_paper_experiment PRIVATE inhand_sim)
if(INHAND_BUILD_TESTS)
  add_test(NAME example.03_paper_experiment_bad_argument COMMAND 03_paper_experiment --task juggle)
  # A short hold of the sphere, then the plots of scripts/plot_results.py from its log.
  add_test(NAME example.03_paper_experiment_hold_and_plots
           COMMAND bash -c "$<TARGET_FILE:03_paper_experiment> --object sphere --task hold --duration 0.3 --out '${CMAKE_CURRENT_BINARY_DIR}/demo_hold' && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/plot_results.py' '${CMAKE_CURRENT_BINARY_DIR}/demo_hold' && test -s '${CMAKE_CURRENT_BINARY_DIR}/demo_hold/fig6_euler.png'")
  set_tests_properties(example.03_paper_experiment_hold_and_plots PROPERTIES LABELS example)
  set_tests_properties(example.03_paper_experiment_bad_argument PROPERTIES LABELS example WILL_FAIL TRUE)
endif()
