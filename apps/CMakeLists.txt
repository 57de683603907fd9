# The applications (need inhand::sim): the paper's experiment, the demo of
# README's first command (paper_experiment), and the reliability campaign
# (campaign: draw the trials, run them in child processes, report). Their
# ctests (label app; the campaign's regression also sim) exercise the options
# and the outputs.

# Simbody's visualizer (paper_experiment --visualize) is a separate program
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

# --- paper_experiment: one run of the paper's experiment ------------------------
add_executable(paper_experiment paper_experiment.cpp)
target_link_libraries(paper_experiment PRIVATE inhand::sim)

# --- campaign: N seeded trials of it (docs/reliability.md) ----------------------
# Its draw, run and report as a library (also linked by the Python module
# inhand_sim, python/), main.cpp the program.
add_library(inhand_campaign STATIC campaign/options.cpp campaign/draw.cpp campaign/run.cpp campaign/report.cpp)
set_target_properties(inhand_campaign PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(inhand_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/campaign)
find_package(CLI11 2.1 CONFIG REQUIRED)  # its command line (campaign/options.cpp)
target_link_libraries(inhand_campaign PUBLIC inhand::sim PRIVATE CLI11::CLI11)
# The renderer of failed trials' keyframes (campaign/run.cpp, renderFailures()).
target_compile_definitions(inhand_campaign PRIVATE INHAND_RENDER_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/render_run.py")
add_executable(campaign campaign/main.cpp)
target_link_libraries(campaign PRIVATE inhand_campaign)

if(NOT INHAND_BUILD_TESTS)
  return()
endif()

# Bad arguments: a message and a non-zero exit.
foreach(_case
    "paper_experiment_bad_argument|paper_experiment|--task;juggle"
    "paper_experiment_bad_servo|paper_experiment|--servo;0,0.03"
    "paper_experiment_bad_load_gains|paper_experiment|--load-gains;500,-1,10"
    "paper_experiment_bad_grasp_on_pose|paper_experiment|--grasp-on-pose;again"
    "paper_experiment_bad_joint_limit|paper_experiment|--joint-limit;THJ5=1.5,-1"
    "paper_experiment_bad_camera|paper_experiment|--camera;30,-0.05"
    "campaign_bad_argument|campaign|--faults;meteor"
    "campaign_bad_oracle_grip|campaign|--oracle-grip;0"
    "campaign_bad_demo_args|campaign|--demo-args;--grip -1"
    "campaign_demo_args_out|campaign|--demo-args;--out elsewhere")
  string(REPLACE "|" ";" _parts "${_case}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _program)
  list(SUBLIST _parts 2 -1 _args)
  add_test(NAME app.${_name} COMMAND ${_program} ${_args})
  set_tests_properties(app.${_name} PROPERTIES LABELS app WILL_FAIL TRUE)
endforeach()
# Refusals: PROGRAM run with each case's arguments (and --out) exits 2 with a
# message matching the case's pattern. A case is "NAME|ARGUMENTS|PATTERN"; the
# test is app.PREFIXNAME.
# (Each case is its own argument ARGV<i>: expanding ARGN as a list would
# re-split a case whose pattern holds an unbalanced '[' or ']'.)
function(inhand_refusal_tests program prefix)
  math(EXPR _last "${ARGC} - 1")
  foreach(_i RANGE 2 ${_last})
    set(_case "${ARGV${_i}}")
    string(REPLACE "|" ";" _parts "${_case}")
    list(GET _parts 0 _name)
    list(GET _parts 1 _args)
    list(GET _parts 2 _pattern)
    add_test(NAME app.${prefix}${_name}
             COMMAND bash -c "out=$($<TARGET_FILE:${program}> ${_args} --out '${CMAKE_CURRENT_BINARY_DIR}/${prefix}${_name}' 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -qE -e \"${_pattern}\"")
    set_tests_properties(app.${prefix}${_name} PROPERTIES LABELS app)
  endforeach()
endfunction()

# The campaign's own options (campaign/options.cpp): the option, the value and the range.
inhand_refusal_tests(campaign campaign_
    "bad_setup|--setup paper|--setup: 'paper' is not one of rated, demo"
    "refuses_non_integer_trials|--trials 1.5|--trials: '1.5' is not an integer"
    "refuses_huge_seed|--seed 1e30|--seed: '1e30' is not an integer"
    "refuses_seed_out_of_range|--seed 90000000000|--seed: S = 90000000000 is outside"
    "refuses_twice_listed_object|--objects box,box|--objects: 'box' is listed twice"
    "refuses_unknown_camera|--camera maybe|--camera: 'maybe' is not one of off, on"
    "refuses_zero_grip|--grip 0|--grip: F = 0 is outside \\(0, 20\\] N"
    "refuses_inverted_mass_range|--mass 0.5,0.1|--mass: '0.5,0.1' is not 0.001 <= LO <= HI <= 5"
    "refuses_one_friction|--friction 0.4|--friction: '0.4' is not two numbers LO,HI"
    "refuses_zero_finger_force|--max-finger-force 0|--max-finger-force: F = 0 is outside \\(0, 50\\] N"
    "refuses_replay_in_demo_args|--demo-args '--from-summary x.json'|--from-summary is read by paper_experiment itself"
    "refuses_unknown_hand|--hand barrett|--hand: unknown hand 'barrett'")

# Values no real rig has, integers that are not, options of another shape or
# task: the option, the value and the range.
inhand_refusal_tests(paper_experiment paper_experiment_
    "refuses_extreme_servo|--servo 1e7,0|--servo: KP = 1e7 is outside \\[0.05, 50\\] N m/rad"
    "refuses_light_object|--mass 1e-9 --object box|--mass: M = 1e-9 is outside \\[0.001, 2\\] kg"
    "refuses_non_integer_seed|--seed 1.5|--seed: '1.5' is not an integer"
    "refuses_box_on_sphere|--box 0.1,0.1,0.1 --object sphere|--box does not apply to --object sphere"
    "refuses_amplitude_on_rotate|--task rotate --amplitude 0.01|--amplitude does not apply to --task rotate"
    "refuses_tactile_only_with_camera|--tactile-only --camera|--tactile-only excludes the camera"
    "refuses_estimator_gain_without_camera|--estimator-gain 0.2|--estimator-gain needs --camera"
    "refuses_tiny_finger_force|--max-finger-force 0.01|--max-finger-force: F = 0.01 is outside"
    "refuses_stuck_finger_beyond_the_hand|--hand allegro --stuck 4,0.5,0.5|--stuck F = 4 is not a finger of the allegro hand"
    "refuses_hand_without_description|--hand ${PROJECT_SOURCE_DIR}/apps/CMakeLists.txt|--hand hand description .*is not valid JSON"
    "refuses_urdf_without_description|--hand nowhere/my_hand.urdf|--hand unknown hand .*none at nowhere/my_hand.hand.json")

# docs/options.md is the option table as --help-markdown prints it (regenerate:
# build/apps/paper_experiment --help-markdown > docs/options.md).
add_test(NAME app.options_doc_is_current
         COMMAND bash -c "$<TARGET_FILE:paper_experiment> --help-markdown | diff -u '${PROJECT_SOURCE_DIR}/docs/options.md' -")
set_tests_properties(app.options_doc_is_current PROPERTIES LABELS app)
# docs/campaign_options.md likewise (build/apps/campaign --help-markdown > docs/campaign_options.md).
add_test(NAME app.campaign_options_doc_is_current
         COMMAND bash -c "$<TARGET_FILE:campaign> --help-markdown | diff -u '${PROJECT_SOURCE_DIR}/docs/campaign_options.md' -")
set_tests_properties(app.campaign_options_doc_is_current PROPERTIES LABELS app)

# Physics the simulator cannot resolve (--allow-extreme lifts the rig ranges):
# the run ends within a bounded time with exit 3, its summary written, and one
# message that says why (a 1e7 N m/rad servo trips the integrator-work
# watchdog), not a hang, an abort or a flood of integrator messages (repeated
# ones are counted: StderrFilter).
foreach(_case
    "extreme_servo|--servo 1e7,0 --object sphere --allow-extreme|watchdog: [0-9]+ integrator steps|[0-9]+ more stderr lines like this one not shown")
  string(REPLACE "|" ";" _parts "${_case}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _args)
  list(GET _parts 2 _pattern)
  list(GET _parts 3 _counted)
  set(_dir "${CMAKE_CURRENT_BINARY_DIR}/demo_${_name}")
  add_test(NAME app.paper_experiment_${_name}
           COMMAND bash -c "$<TARGET_FILE:paper_experiment> ${_args} --task hold --duration 0.5 --out '${_dir}' >/dev/null 2>'${_dir}.err'; rc=$?; cat '${_dir}.err'; test $rc -eq 3 && grep -qE '${_pattern}' '${_dir}.err' && grep -qE '${_counted}' '${_dir}.err' && test $(wc -l < '${_dir}.err') -lt 12 && grep -q '\"ok\": false' '${_dir}/summary.json'")
  set_tests_properties(app.paper_experiment_${_name} PROPERTIES LABELS "app;sim" TIMEOUT 120)
endforeach()
# Boxes of 1e-9 to 1e-12 kg: whether the integrator fails at the release (near
# t = 1.44 s) depends on the last bit of the contact forces, so the test runs
# four masses. Each run ends with its verdict (exit 0 or 1) or with exit 3, its
# summary written and one "simulator error" message on under 12 lines; at
# least one of them makes the integrator fail.
set(_dir "${CMAKE_CURRENT_BINARY_DIR}/demo_extreme_light_object")
add_test(NAME app.paper_experiment_extreme_light_object
         COMMAND bash -c "failed=0; for m in 1e-9 1e-10 1e-11 1e-12; do $<TARGET_FILE:paper_experiment> --mass $m --object box --allow-extreme --task hold --duration 0.5 --out '${_dir}'_$m >/dev/null 2>'${_dir}'_$m.err; rc=$?; cat '${_dir}'_$m.err; test -s '${_dir}'_$m/summary.json || exit 1; test $(wc -l < '${_dir}'_$m.err) -lt 12 || exit 1; case $rc in 0|1) ;; 3) grep -q 'simulator error at t = ' '${_dir}'_$m.err && grep -q '\"ok\": false' '${_dir}'_$m/summary.json || exit 1; failed=$((failed + 1)) ;; *) exit 1 ;; esac; done; echo \"integrator failures: $failed of 4\"; test $failed -ge 1")
set_tests_properties(app.paper_experiment_extreme_light_object PROPERTIES LABELS "app;sim" TIMEOUT 300)

# --out creates the folder with its missing parents (MuJoCo, a short hold; its
# verdict does not matter here, exit 0 or 1), and a folder that cannot be made
# (a file in the way) is refused: exit 2.
set(_nested "${CMAKE_CURRENT_BINARY_DIR}/demo_nested")
add_test(NAME app.paper_experiment_creates_nested_out
         COMMAND bash -c "rm -rf '${_nested}' && $<TARGET_FILE:paper_experiment> --engine mujoco --object sphere --task hold --duration 0.05 --out '${_nested}/a/b'; rc=$?; test $rc -le 1 && test -s '${_nested}/a/b/summary.json' && touch '${_nested}/file' && out=$($<TARGET_FILE:paper_experiment> --out '${_nested}/file/c' 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q 'cannot create .*file/c'")
set_tests_properties(app.paper_experiment_creates_nested_out PROPERTIES LABELS "app;sim" TIMEOUT 120)

# A run judges itself: with 1 m of contact-position noise (--allow-extreme: far
# past the rig's 2 cm) the controller rejects
# every contact and never controls the grasp, and though the object stays in
# the hand the verdict fails (exit 1) and names the check.
add_test(NAME app.paper_experiment_absurd_noise_fails
         COMMAND bash -c "$<TARGET_FILE:paper_experiment> --noise 1,0 --allow-extreme --object sphere --task hold --duration 0.5 --out '${CMAKE_CURRENT_BINARY_DIR}/demo_absurd_noise' > '${CMAKE_CURRENT_BINARY_DIR}/demo_absurd_noise.out'; rc=$?; cat '${CMAKE_CURRENT_BINARY_DIR}/demo_absurd_noise.out'; test $rc -eq 1 && grep -q 'FAIL. controller active' '${CMAKE_CURRENT_BINARY_DIR}/demo_absurd_noise.out' && grep -A1 '\"name\": \"controller active\"' '${CMAKE_CURRENT_BINARY_DIR}/demo_absurd_noise/summary.json' | grep -q '\"pass\": false'")
set_tests_properties(app.paper_experiment_absurd_noise_fails PROPERTIES LABELS "app;sim" TIMEOUT 120)

# A summary reproduces its run: summary.json records every parameter and the
# command line, and --from-summary replays it to the same per-cycle log; a file
# that is not a summary is refused (exit 2).
set(_replay "${CMAKE_CURRENT_BINARY_DIR}/demo_replay")
add_test(NAME app.paper_experiment_replay_from_summary
         COMMAND bash -c "set -e; mkdir -p '${_replay}'; $<TARGET_FILE:paper_experiment> --object box --mass 0.08 --friction 0.9,0.7 --noise paper --seed 3 --task hold --duration 0.2 --out '${_replay}/first' >/dev/null; $<TARGET_FILE:paper_experiment> --from-summary '${_replay}/first/summary.json' --out '${_replay}/again' >/dev/null; cmp '${_replay}/first/log.csv' '${_replay}/again/log.csv'; grep -q '\"static_friction\": 0.9' '${_replay}/again/summary.json'; echo '{}' > '${_replay}/empty.json'; rc=0; $<TARGET_FILE:paper_experiment> --from-summary '${_replay}/empty.json' --out '${_replay}/none' || rc=$?; test $rc -eq 2")
set_tests_properties(app.paper_experiment_replay_from_summary PROPERTIES LABELS "app;sim" TIMEOUT 120)

# A short hold of the sphere, then the plots of scripts/plot_results.py from its log.
add_test(NAME app.paper_experiment_hold_and_plots
         COMMAND bash -c "$<TARGET_FILE:paper_experiment> --object sphere --task hold --duration 0.3 --out '${CMAKE_CURRENT_BINARY_DIR}/demo_hold' && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/plot_results.py' '${CMAKE_CURRENT_BINARY_DIR}/demo_hold' && test -s '${CMAKE_CURRENT_BINARY_DIR}/demo_hold/fig6_euler.png'")
set_tests_properties(app.paper_experiment_hold_and_plots PROPERTIES LABELS app)
# A hand from its URDF and the description beside it: grasped and held,
# and summary.json records the path given.
set(_urdf_hand "${CMAKE_CURRENT_BINARY_DIR}/demo_urdf_hand")
add_test(NAME app.paper_experiment_hand_from_urdf
         COMMAND bash -c "set -e; $<TARGET_FILE:paper_experiment> --hand '${PROJECT_SOURCE_DIR}/models/urdf/three_finger_hand.urdf' --object box --task hold --duration 0.3 --engine mujoco --out '${_urdf_hand}'; grep -q '\"hand\": \"${PROJECT_SOURCE_DIR}/models/urdf/three_finger_hand.urdf\"' '${_urdf_hand}/summary.json'")
set_tests_properties(app.paper_experiment_hand_from_urdf PROPERTIES LABELS "app;sim")
# The campaign with that hand: every trial runs it (its command line names the path).
add_test(NAME app.campaign_hand_from_urdf
         COMMAND bash -c "set -e; $<TARGET_FILE:campaign> --hand '${PROJECT_SOURCE_DIR}/models/urdf/allegro_hand.urdf' --trials 2 --engine mujoco --render-failures 0 --out '${_urdf_hand}_campaign'; test $(grep -c -- '--hand ${PROJECT_SOURCE_DIR}/models/urdf/allegro_hand.urdf' '${_urdf_hand}_campaign/trials.csv') -eq 2")
set_tests_properties(app.campaign_hand_from_urdf PROPERTIES LABELS "app;sim")
# scripts/render_run.py on a short run: keyframes and the animation exist
# and are pictures, not blank canvases (hundreds of colours).
set(_render "${CMAKE_CURRENT_BINARY_DIR}/demo_render")
add_test(NAME app.render_run_pictures
         COMMAND bash -c "set -e; $<TARGET_FILE:paper_experiment> --object box --task hold --duration 0.3 --geometry-every 20 --out '${_render}' >/dev/null; /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/render_run.py' '${_render}'; for f in '${_render}'/keyframe_*.png '${_render}'/animation.gif; do /usr/bin/python3 -c \"import sys; from PIL import Image; im = Image.open(sys.argv[1]); n = len(set(im.convert('RGB').getdata())); print(sys.argv[1], im.size, getattr(im, 'n_frames', 1), n); sys.exit(0 if im.size[0] >= 300 and n >= 50 else 1)\" \"$f\"; done; test $(ls '${_render}'/keyframe_*.png | wc -l) -ge 4")
set_tests_properties(app.render_run_pictures PROPERTIES LABELS app)
# A campaign's failed trial comes with its keyframes, linked from summary.md
# (1 m of contact noise: the controller never controls the grasp).
add_test(NAME app.campaign_renders_failures
         COMMAND bash -c "out='${CMAKE_CURRENT_BINARY_DIR}/campaign_failure'; rm -rf \"$out\"; $<TARGET_FILE:campaign> --trials 1 --tasks translate --faults none --noise 0 --tactile off --dropouts off --demo-args '--noise 1,0 --allow-extreme' --jobs 1 --out \"$out\"; grep -q 'keyframes](failures/trial_0/)' \"$out/summary.md\" && ls \"$out\"/failures/trial_0/keyframe_*.png")
set_tests_properties(app.campaign_renders_failures PROPERTIES LABELS "app;sim" TIMEOUT 300)
# --max-finger-force with a release grip that asks for more: the controller
# starts at the ceiling, and no finger's force target exceeds the maximum
# (summary.json's grip.max_force_target, the thumb's balancing target at it).
add_test(NAME app.paper_experiment_max_finger_force
         COMMAND bash -c "$<TARGET_FILE:paper_experiment> --engine mujoco --object sphere --task hold --duration 0.5 --max-finger-force 2 --release-grip 3,60,0.01 --out '${CMAKE_CURRENT_BINARY_DIR}/demo_max_finger_force' >/dev/null && /usr/bin/python3 -c 'import json, sys; g = json.load(open(\"${CMAKE_CURRENT_BINARY_DIR}/demo_max_finger_force/summary.json\"))[\"grip\"]; print(g); sys.exit(0 if 1.9 < g[\"max_force_target\"] <= 2.0 else 1)'")
set_tests_properties(app.paper_experiment_max_finger_force PROPERTIES LABELS "app;sim")
# scripts/plot_estimate.py on a short run with the camera: true, estimated and camera pose.
add_test(NAME app.plot_estimate_camera_run
         COMMAND bash -c "$<TARGET_FILE:paper_experiment> --camera --object sphere --task hold --duration 0.5 --out '${CMAKE_CURRENT_BINARY_DIR}/demo_camera_plot' >/dev/null && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/plot_estimate.py' '${CMAKE_CURRENT_BINARY_DIR}/demo_camera_plot' && test $(stat -c %s '${CMAKE_CURRENT_BINARY_DIR}/demo_camera_plot/estimate.png') -gt 20000")
set_tests_properties(app.plot_estimate_camera_run PROPERTIES LABELS app)
# --visualize without a display: the run goes on and says why nothing is shown.
add_test(NAME app.paper_experiment_visualize_without_display
         COMMAND bash -c "set -o pipefail; env -u DISPLAY $<TARGET_FILE:paper_experiment> --visualize --object sphere --task hold --duration 0.2 --out '${CMAKE_CURRENT_BINARY_DIR}/demo_visualize_none' | tee /dev/stderr | grep 'visualizer: not shown (no display' >/dev/null")
set_tests_properties(app.paper_experiment_visualize_without_display PROPERTIES LABELS app)
# --visualize on a virtual display (xvfb-run, installed by scripts/setup.sh):
# the visualizer program starts and is sent frames.
find_program(INHAND_XVFB_RUN xvfb-run)
if(INHAND_SIMBODY_VISUALIZER AND INHAND_XVFB_RUN)
  add_test(NAME app.paper_experiment_visualize_xvfb
           COMMAND bash -c "set -o pipefail; ${INHAND_XVFB_RUN} -a $<TARGET_FILE:paper_experiment> --visualize --object sphere --task hold --duration 0.2 --out '${CMAKE_CURRENT_BINARY_DIR}/demo_visualize_xvfb' | tee /dev/stderr | grep -E 'visualizer: running; [1-9][0-9]* frames shown' >/dev/null")
  set_tests_properties(app.paper_experiment_visualize_xvfb PROPERTIES LABELS app TIMEOUT 120)
endif()

# A fixed-seed subset of the campaign as a regression test (trials 1-3 of seed
# 11: the box translated with 1x noise, the tactile array, dropouts and a mass
# change; with 2x noise and 50 stale cycles; waypoints with 1x noise, dropouts
# and 50 stale cycles; the default setup, rated; masses and friction from the
# earlier ranges, 10-300 g and mu 0.4-1.2): all must succeed, never
# command a NaN or an out-of-limit target, and name the stale data and the
# dropouts (the campaign's exit status).
add_test(NAME app.campaign_regression
         COMMAND campaign --trials 3 --first 1 --seed 11 --mass 0.01,0.3 --friction 0.4,1.2 --jobs 2 --require-success
                 --out ${CMAKE_CURRENT_BINARY_DIR}/campaign_regression)
set_tests_properties(app.campaign_regression PROPERTIES LABELS "app;sim" TIMEOUT 300
                     FIXTURES_SETUP campaign_regression_out)
# The friction-margin plots (scripts/plot_margin.py) of that campaign, at 1 N
# and at the 5 N ceiling (--at-max).
add_test(NAME app.campaign_margin_plot
         COMMAND bash -c "/usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/plot_margin.py' '${CMAKE_CURRENT_BINARY_DIR}/campaign_regression=regression' --out '${CMAKE_CURRENT_BINARY_DIR}/campaign_regression/margin' && test -s '${CMAKE_CURRENT_BINARY_DIR}/campaign_regression/margin.png' && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/plot_margin.py' '${CMAKE_CURRENT_BINARY_DIR}/campaign_regression=regression' --at-max 5 --out '${CMAKE_CURRENT_BINARY_DIR}/campaign_regression/margin_at_max' && test -s '${CMAKE_CURRENT_BINARY_DIR}/campaign_regression/margin_at_max.png'")
set_tests_properties(app.campaign_margin_plot PROPERTIES LABELS "app;sim"
                     FIXTURES_REQUIRED campaign_regression_out)
# Its grip report: all three draws holdable at 5 N per finger (margins 5.3, 5.6
# and 12.9), the mass fault's too after the change (3.7), and the efficiency's
# median, trial 2's 14.866 N over 0.107875 kg g / 0.50283 = 7.06.
add_test(NAME app.campaign_grip_report
         COMMAND bash -c "f='${CMAKE_CURRENT_BINARY_DIR}/campaign_regression/summary.md'; grep -q 'holdable draws: 3 / 3; success over them: 3 / 3' \"$f\" && grep -q 'holdable after the change: 1 / 1' \"$f\" && grep -q 'median 7.06,' \"$f\"")
set_tests_properties(app.campaign_grip_report PROPERTIES LABELS "app;sim"
                     FIXTURES_REQUIRED campaign_regression_out)
# Its trials ran with the default setup, rated: every command line has its options.
add_test(NAME app.campaign_rated_setup
         COMMAND bash -c "test $(grep -c -- '--servo 8,0.06 --grip 2.5' '${CMAKE_CURRENT_BINARY_DIR}/campaign_regression/trials.csv') -eq 3 && grep -q '^Setup: rated' '${CMAKE_CURRENT_BINARY_DIR}/campaign_regression/summary.md'")
set_tests_properties(app.campaign_rated_setup PROPERTIES LABELS "app;sim"
                     FIXTURES_REQUIRED campaign_regression_out)
