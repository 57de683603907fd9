# The simulator's tests: the rig's kinematics against the library's, contact
# sensing, the sensor and camera models, the command line and its fuzz (label unit), and the simulations of grasp,
# hold and the paper's experiments (label sim: seconds each, still run by CI).
inhand_add_test(test_sim test_sim_kinematics.cpp test_sim_contact.cpp test_sensors.cpp test_camera.cpp test_hands.cpp
                test_verdict.cpp test_cli.cpp test_stderr_filter.cpp)
target_link_libraries(test_sim PRIVATE inhand::sim)
target_compile_definitions(test_sim PRIVATE INHAND_SIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models/urdf")
inhand_add_test(test_sim_grasp LABEL sim test_grasp.cpp test_experiment.cpp test_mujoco.cpp test_other_hands.cpp)
target_link_libraries(test_sim_grasp PRIVATE inhand::sim)
