add_executable(01_kinematics 01_kinematics.cpp)
target_link_libraries(01_kinematics PRIVATE inhand_dev_flags)

if(INHAND_BUILD_TESTS)
  add_test(NAME example.01_kinematics COMMAND 01_kinematics)
  set_tests_properties(example.01_kinematics PROPERTIES LABELS example
    PASS_REGULAR_EXPRESSION "FF +tip")
endif()

# --- the Simbody harness (a library the example programs and end-to-end tests link)
find_package(Simbody CONFIG REQUIRED)
add_library(inhand_sim STATIC harness/simulation.cpp harness/sensors.cpp harness/control_loop.cpp harness/grasp.cpp)
target_include_directories(inhand_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/harness)
target_include_directories(inhand_sim SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
target_link_libraries(inhand_sim PUBLIC inhand_dev_flags ${Simbody_LIBRARIES})
