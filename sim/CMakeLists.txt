# The simulator: a Simbody rig of the hand and the paper's objects built from
# the library's model data, sensors, the control-loop driver, the grasp routine
# and the paper's experiment (docs/simulation.md). Target inhand::sim, a static
# library that the applications (apps/), the tutorial 06 and the end-to-end
# tests link. Headers: sim/include/inhand_sim/, sources: sim/src/.
add_library(inhand_sim STATIC
  src/simulation.cpp src/sensors.cpp src/camera.cpp src/control_loop.cpp src/grasp.cpp src/hands.cpp src/experiment.cpp
  src/verdict.cpp src/summary.cpp src/cli.cpp src/stderr_filter.cpp src/geometry_log.cpp
  src/engine.cpp src/mujoco_engine.cpp src/hand_description.cpp)
add_library(inhand::sim ALIAS inhand_sim)
set_target_properties(inhand_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into the Python module too
target_include_directories(inhand_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(inhand_sim SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
find_package(nlohmann_json 3 REQUIRED)  # summary.json (Debian nlohmann-json3-dev)
find_package(Threads REQUIRED)  # src/stderr_filter.cpp's reader thread
target_link_libraries(inhand_sim PUBLIC inhand_dev_flags ${Simbody_LIBRARIES} Threads::Threads)
target_link_libraries(inhand_sim PRIVATE nlohmann_json::nlohmann_json)
# Hand description files (src/hand_description.cpp) name a URDF: read with
# inhand::urdf when it is built, else the loader says it is missing.
if(TARGET inhand::urdf)
  target_link_libraries(inhand_sim PRIVATE inhand::urdf)
  target_compile_definitions(inhand_sim PRIVATE INHAND_SIM_WITH_URDF=1)
else()
  target_compile_definitions(inhand_sim PRIVATE INHAND_SIM_WITH_URDF=0)
endif()
# The command line (src/cli.cpp): CLI11, header-only (Debian libcli11-dev).
find_package(CLI11 2.1 CONFIG REQUIRED)
target_link_libraries(inhand_sim PRIVATE CLI11::CLI11)
# The second engine (src/mujoco_engine.cpp): MuJoCo's C API (Debian
# libmujoco-dev). Its CMake package asks for qhull headers the C API does not
# need, so the header and the library are found directly.
find_path(INHAND_MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(INHAND_MUJOCO_LIBRARY mujoco REQUIRED)
target_include_directories(inhand_sim SYSTEM PRIVATE ${INHAND_MUJOCO_INCLUDE_DIR})
target_link_libraries(inhand_sim PRIVATE ${INHAND_MUJOCO_LIBRARY})

if(INHAND_BUILD_TESTS)
  add_subdirectory(tests)
endif()
