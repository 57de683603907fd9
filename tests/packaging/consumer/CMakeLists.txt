# A tiny robot project that uses inhand, either installed (find_package) or
# vendored (add_subdirectory). Built by tests/packaging/run_packaging_test.cmake.
cmake_minimum_required(VERSION 3.16)
project(inhand_consumer LANGUAGES CXX)

set(INHAND_CONSUMER_MODE find_package CACHE STRING "find_package or add_subdirectory")
if(INHAND_CONSUMER_MODE STREQUAL "find_package")
  find_package(inhand 0.1 CONFIG REQUIRED)
elseif(INHAND_CONSUMER_MODE STREQUAL "add_subdirectory")
  add_subdirectory(${INHAND_SOURCE_DIR} inhand)
  foreach(t test_core test_kinematics inhand_header_check)
    if(TARGET ${t})
      message(FATAL_ERROR "inhand's tests must be off when it is not the top-level project (found ${t})")
    endif()
  endforeach()
else()
  message(FATAL_ERROR "unknown INHAND_CONSUMER_MODE '${INHAND_CONSUMER_MODE}'")
endif()

add_executable(inhand_consumer main.cpp)
target_link_libraries(inhand_consumer PRIVATE inhand::inhand)
