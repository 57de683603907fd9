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

# --- the Simbody harness (a library the example programs and end-to-end tests link)
find_package(Simbody CONFIG REQUIRED)
add_library(inhand_sim STATIC harness/simulation.cpp harness/sensors.cpp harness/control_loop.cpp harness/grasp.cpp
            harness/experiment.cpp harness/cli.cpp)
target_include_directories(inhand_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/harness)
target_include_directories(inhand_sim SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
target_link_libraries(inhand_sim PUBLIC inhand_dev_flags ${Simbody_LIBRARIES})

# Simbody's visualizer (07_paper_experiment --visualize) is a separate program
# that the Visualizer class looks for, first, next to the running executable.
# Debian's libsimbody3.7 asks for the debug build's name, simbody-visualizer_d,
# which the package does not ship: link both names to the installed program here.
find_program(INHAND_SIMBODY_VISUALIZER simbody-visualizer
             PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/simbody/libexec /usr/libexec/simbody
                   ${Simbody_ROOT_DIR}/libexec/simbody NO_DEFAULT_PATH)
if(INHAND_SIMBODY_VISUALIZER)
  foreach(_name simbody-visualizer simbody-visualizer_d)
    file(CREATE_LINK ${INHAND_SIMBODY_VISUALIZER} ${CMAKE_CURRENT_BINARY_DIR}/${_name} SYMBOLIC)
  endforeach()
endif()

# --- 06-07: the Simbody harness, then the controller in it -----------------------
add_executable(06_grasp_hold 06_grasp_hold.cpp)
target_link_libraries(06_grasp_hold PRIVATE inhand_sim)
if(INHAND_BUILD_TESTS)
  add_test(NAME example.06_grasp_hold COMMAND 06_grasp_hold --object sphere --hold 0.5
           --csv ${CMAKE_CURRENT_BINARY_DIR}/06_grasp_hold.csv)
  set_tests_properties(example.06_grasp_hold PROPERTIES LABELS example
    PASS_REGULAR_EXPRESSION "held \\(< 2 mm\\)")
  add_test(NAME example.06_grasp_hold_bad_argument COMMAND 06_grasp_hold --object teapot)
  set_tests_properties(example.06_grasp_hold_bad_argument PROPERTIES LABELS example WILL_FAIL TRUE)
endif()

add_executable(07_paper_experiment 07_paper_experiment.cpp)
target_link_libraries(07_paper_experiment PRIVATE inhand_sim)
if(INHAND_BUILD_TESTS)
  add_test(NAME example.07_paper_experiment_bad_argument COMMAND 07_paper_experiment --task juggle)
  # A short hold of the sphere, then the plots of scripts/plot_results.py from its log.
  add_test(NAME example.07_paper_experiment_hold_and_plots
           COMMAND bash -c "$<TARGET_FILE:07_paper_experiment> --object sphere --task hold --duration 0.3 --out '${CMAKE_CURRENT_BINARY_DIR}/demo_hold' && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/plot_results.py' '${CMAKE_CURRENT_BINARY_DIR}/demo_hold' && test -s '${CMAKE_CURRENT_BINARY_DIR}/demo_hold/fig6_euler.png'")
  set_tests_properties(example.07_paper_experiment_hold_and_plots PROPERTIES LABELS example)
  set_tests_properties(example.07_paper_experiment_bad_argument PROPERTIES LABELS example WILL_FAIL TRUE)
  add_test(NAME example.07_paper_experiment_bad_servo COMMAND 07_paper_experiment --servo 0,0.03)
  add_test(NAME example.07_paper_experiment_bad_load_gains COMMAND 07_paper_experiment --load-gains 500,-1,10)
  add_test(NAME example.07_paper_experiment_bad_grasp_on_pose COMMAND 07_paper_experiment --grasp-on-pose again)
  add_test(NAME example.07_paper_experiment_bad_joint_limit COMMAND 07_paper_experiment --joint-limit THJ5=1.5,-1)
  set_tests_properties(example.07_paper_experiment_bad_servo example.07_paper_experiment_bad_load_gains
    example.07_paper_experiment_bad_grasp_on_pose example.07_paper_experiment_bad_joint_limit
    PROPERTIES LABELS example WILL_FAIL TRUE)
  # --visualize without a display: the run goes on and says why nothing is shown.
  add_test(NAME example.07_visualize_without_display
           COMMAND bash -c "set -o pipefail; env -u DISPLAY $<TARGET_FILE:07_paper_experiment> --visualize --object sphere --task hold --duration 0.2 --out '${CMAKE_CURRENT_BINARY_DIR}/demo_visualize_none' | tee /dev/stderr | grep 'visualizer: not shown (no display' >/dev/null")
  set_tests_properties(example.07_visualize_without_display PROPERTIES LABELS example)
  # --visualize on a virtual display (xvfb-run, installed by scripts/setup.sh):
  # the visualizer program starts and is sent frames.
  find_program(INHAND_XVFB_RUN xvfb-run)
  if(INHAND_SIMBODY_VISUALIZER AND INHAND_XVFB_RUN)
    add_test(NAME example.07_visualize_xvfb
             COMMAND bash -c "set -o pipefail; ${INHAND_XVFB_RUN} -a $<TARGET_FILE:07_paper_experiment> --visualize --object sphere --task hold --duration 0.2 --out '${CMAKE_CURRENT_BINARY_DIR}/demo_visualize_xvfb' | tee /dev/stderr | grep -E 'visualizer: running; [1-9][0-9]* frames shown' >/dev/null")
    set_tests_properties(example.07_visualize_xvfb PROPERTIES LABELS example TIMEOUT 120)
  endif()
endif()

# --- 08: the reliability campaign (docs/reliability.md) ---------------------------
add_executable(08_campaign 08_campaign.cpp)
target_link_libraries(08_campaign PRIVATE inhand_sim)
if(INHAND_BUILD_TESTS)
  # A fixed-seed subset as a regression test (trials 1-3 of seed 11: the box
  # translated with 1x noise, the tactile array, dropouts and a mass change; with
  # 2x noise and 50 stale cycles; waypoints with 1x noise, dropouts and 50 stale
  # cycles; the default setup, rated): all must succeed, never command a NaN or
  # an out-of-limit target, and name the stale data and the dropouts
  # (08_campaign's exit status).
  add_test(NAME example.08_campaign_regression
           COMMAND 08_campaign --trials 3 --first 1 --seed 11 --jobs 2 --require-success
                   --out ${CMAKE_CURRENT_BINARY_DIR}/campaign_regression)
  set_tests_properties(example.08_campaign_regression PROPERTIES LABELS "example;sim" TIMEOUT 300
                       FIXTURES_SETUP campaign_regression_out)
  # The friction-margin plot (scripts/plot_margin.py) of that campaign.
  add_test(NAME example.08_campaign_margin_plot
           COMMAND bash -c "/usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/plot_margin.py' '${CMAKE_CURRENT_BINARY_DIR}/campaign_regression=regression' --out '${CMAKE_CURRENT_BINARY_DIR}/campaign_regression/margin' && test -s '${CMAKE_CURRENT_BINARY_DIR}/campaign_regression/margin.png'")
  set_tests_properties(example.08_campaign_margin_plot PROPERTIES LABELS "example;sim"
                       FIXTURES_REQUIRED campaign_regression_out)
  # Its trials ran with the default setup, rated: every command line has its options.
  add_test(NAME example.08_campaign_rated_setup
           COMMAND bash -c "test $(grep -c -- '--servo 8,0.06 --grip 2.5' '${CMAKE_CURRENT_BINARY_DIR}/campaign_regression/trials.csv') -eq 3 && grep -q '^Setup: rated' '${CMAKE_CURRENT_BINARY_DIR}/campaign_regression/summary.md'")
  set_tests_properties(example.08_campaign_rated_setup PROPERTIES LABELS "example;sim"
                       FIXTURES_REQUIRED campaign_regression_out)
  add_test(NAME example.08_campaign_bad_argument COMMAND 08_campaign --faults meteor)
  set_tests_properties(example.08_campaign_bad_argument PROPERTIES LABELS example WILL_FAIL TRUE)
  add_test(NAME example.08_campaign_bad_setup COMMAND 08_campaign --setup paper)
  set_tests_properties(example.08_campaign_bad_setup PROPERTIES LABELS example
                       PASS_REGULAR_EXPRESSION "--setup needs rated or demo")
  add_test(NAME example.08_campaign_bad_oracle_grip COMMAND 08_campaign --oracle-grip 0)
  set_tests_properties(example.08_campaign_bad_oracle_grip PROPERTIES LABELS example WILL_FAIL TRUE)
  # --demo-args goes through the demo's parser before any trial runs.
  add_test(NAME example.08_campaign_bad_demo_args COMMAND 08_campaign --demo-args "--grip -1")
  add_test(NAME example.08_campaign_demo_args_out COMMAND 08_campaign --demo-args "--out elsewhere")
  set_tests_properties(example.08_campaign_bad_demo_args example.08_campaign_demo_args_out
    PROPERTIES LABELS example WILL_FAIL TRUE)
endif()

