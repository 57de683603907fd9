cmake_minimum_required(VERSION 3.16)

project(inhand
  VERSION 0.1.0
  DESCRIPTION "Header-only C++17 in-hand manipulation control of unknown objects"
  LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(INHAND_TOP_LEVEL ON)
else()
  set(INHAND_TOP_LEVEL OFF)
endif()

option(INHAND_BUILD_TESTS "Build the GoogleTest suites" ${INHAND_TOP_LEVEL})
option(INHAND_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${INHAND_TOP_LEVEL})
option(INHAND_BUILD_EXAMPLES "Build the example programs" ${INHAND_TOP_LEVEL})
option(INHAND_INSTALL "Generate the install and export rules" ${INHAND_TOP_LEVEL})
option(INHAND_WARNINGS_AS_ERRORS "Treat compiler warnings as errors in inhand's own targets" ${INHAND_TOP_LEVEL})

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# --- the library: headers only, Eigen only ------------------------------------
add_library(inhand INTERFACE)
add_library(inhand::inhand ALIAS inhand)
target_include_directories(inhand INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(inhand INTERFACE cxx_std_17)
target_link_libraries(inhand INTERFACE Eigen3::Eigen)

# --- build settings for inhand's own programs (not exported) -------------------
if(INHAND_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_library(inhand_dev_flags INTERFACE)
target_compile_options(inhand_dev_flags INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>
  $<$<AND:$<CXX_COMPILER_ID:GNU,Clang>,$<BOOL:${INHAND_WARNINGS_AS_ERRORS}>>:-Werror>)
target_link_libraries(inhand_dev_flags INTERFACE inhand::inhand)

if(INHAND_BUILD_TESTS)
  enable_testing()
endif()
# Examples first: the end-to-end tests link the Simbody harness library built there.
if(INHAND_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(INHAND_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(INHAND_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# --- install + export: find_package(inhand CONFIG) ------------------------------
if(INHAND_INSTALL)
  include(CMakePackageConfigHelpers)
  set(INHAND_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/inhand)
  install(DIRECTORY include/inhand DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS inhand EXPORT inhandTargets)
  install(EXPORT inhandTargets NAMESPACE inhand:: DESTINATION ${INHAND_CMAKE_DIR})
  configure_package_config_file(cmake/inhandConfig.cmake.in
    ${PROJECT_BINARY_DIR}/inhandConfig.cmake
    INSTALL_DESTINATION ${INHAND_CMAKE_DIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/inhandConfigVersion.cmake
    VERSION ${PROJECT_VERSION}
    COMPATIBILITY SameMajorVersion
    ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/inhandConfig.cmake ${PROJECT_BINARY_DIR}/inhandConfigVersion.cmake
    DESTINATION ${INHAND_CMAKE_DIR})
endif()
