# A tiny robot project that uses inhand, installed (find_package), vendored
# (add_subdirectory) or fetched (FetchContent, from a local source tree: no
# network). Built by tests/packaging/run_packaging_test.cmake.
cmake_minimum_required(VERSION 3.16)
project(inhand_consumer LANGUAGES CXX)

set(INHAND_CONSUMER_MODE find_package CACHE STRING "find_package, add_subdirectory or fetch_content")
set(INHAND_EXPECTED_VERSION "" CACHE STRING "The version inhand must report (from include/inhand/version.hpp)")

if(INHAND_CONSUMER_MODE STREQUAL "find_package")
  find_package(inhand 0.1 CONFIG REQUIRED)
elseif(INHAND_CONSUMER_MODE STREQUAL "add_subdirectory")
  add_subdirectory(${INHAND_SOURCE_DIR} inhand)
elseif(INHAND_CONSUMER_MODE STREQUAL "fetch_content")
  include(FetchContent)
  # A real project gives GIT_REPOSITORY + GIT_TAG (or a release URL); the test
  # points at the source tree so that it runs offline and sees uncommitted work.
  FetchContent_Declare(inhand SOURCE_DIR ${INHAND_SOURCE_DIR})
  FetchContent_MakeAvailable(inhand)
else()
  message(FATAL_ERROR "unknown INHAND_CONSUMER_MODE '${INHAND_CONSUMER_MODE}'")
endif()

if(NOT INHAND_CONSUMER_MODE STREQUAL "find_package")
  # Vendored: inhand's own tests, examples, benchmarks, docs, simulator and apps stay off.
  foreach(t test_core test_kinematics inhand_header_check inhand_docs inhand_sim paper_experiment campaign)
    if(TARGET ${t})
      message(FATAL_ERROR "inhand's ${t} must be off when it is not the top-level project")
    endif()
  endforeach()
endif()
# find_package sets inhand_VERSION from the installed version file; vendored, the
# version is the headers' (inhand::kVersionString, checked by main.cpp).
if(INHAND_CONSUMER_MODE STREQUAL "find_package" AND INHAND_EXPECTED_VERSION
   AND NOT inhand_VERSION VERSION_EQUAL INHAND_EXPECTED_VERSION)
  message(FATAL_ERROR "inhand reports version '${inhand_VERSION}', expected '${INHAND_EXPECTED_VERSION}'")
endif()

add_executable(inhand_consumer main.cpp)
set(_consumer_targets inhand_consumer)
# docs/realtime.md's sketch: start-up allocation, then step() in a loop. Built in
# the find_package mode only (a controller instantiation costs ~30 s to compile;
# the other modes differ in how inhand is found, not in what compiles).
if(INHAND_CONSUMER_MODE STREQUAL "find_package")
  add_executable(inhand_realtime_loop realtime_loop.cpp)
  list(APPEND _consumer_targets inhand_realtime_loop)
endif()
foreach(t IN LISTS _consumer_targets)
  target_link_libraries(${t} PRIVATE inhand::inhand)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${t} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  endif()
endforeach()
if(INHAND_EXPECTED_VERSION)
  target_compile_definitions(inhand_consumer PRIVATE INHAND_EXPECTED_VERSION="${INHAND_EXPECTED_VERSION}")
endif()
