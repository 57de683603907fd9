cmake_minimum_required(VERSION 3.16)

# The version is written once, in include/inhand/version.hpp.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/inhand/version.hpp _inhand_version_lines
  REGEX "^#define INHAND_VERSION_(MAJOR|MINOR|PATCH) +[0-9]+$")
foreach(_part MAJOR MINOR PATCH)
  string(REGEX MATCH "INHAND_VERSION_${_part} +([0-9]+)" _match "${_inhand_version_lines}")
  if(NOT _match)
    message(FATAL_ERROR "include/inhand/version.hpp: INHAND_VERSION_${_part} not found")
  endif()
  set(_inhand_version_${_part} ${CMAKE_MATCH_1})
endforeach()

project(inhand
  VERSION ${_inhand_version_MAJOR}.${_inhand_version_MINOR}.${_inhand_version_PATCH}
  DESCRIPTION "Header-only C++17 in-hand manipulation control of unknown objects"
  LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(INHAND_TOP_LEVEL ON)
else()
  set(INHAND_TOP_LEVEL OFF)
endif()

option(INHAND_BUILD_TESTS "Build the GoogleTest suites" ${INHAND_TOP_LEVEL})
option(INHAND_HEADER_CHECK "With the tests: compile every public header on its own" ON)
option(INHAND_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${INHAND_TOP_LEVEL})
option(INHAND_BUILD_EXAMPLES "Build the example programs" ${INHAND_TOP_LEVEL})
option(INHAND_BUILD_APPS "Build the applications: the paper's experiment and the campaign (need the simulator)" ${INHAND_TOP_LEVEL})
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

# --- optional: URDF loading, include/inhand/io/ (needs urdfdom) -------------------
# inhand::urdf = inhand::inhand + urdfdom; INHAND_URDF_DIR names the folder of the
# shipped URDFs (the source tree here, share/inhand/urdf when installed).
find_package(urdfdom CONFIG QUIET)
option(INHAND_WITH_URDF "Build the inhand::urdf target (URDF loading, needs urdfdom)" ${urdfdom_FOUND})
if(INHAND_WITH_URDF)
  if(NOT urdfdom_FOUND)
    find_package(urdfdom CONFIG REQUIRED)
  endif()
  add_library(inhand_urdf INTERFACE)
  add_library(inhand::urdf ALIAS inhand_urdf)
  set_target_properties(inhand_urdf PROPERTIES EXPORT_NAME urdf)
  target_link_libraries(inhand_urdf INTERFACE inhand::inhand urdfdom::urdfdom_model)
  target_compile_definitions(inhand_urdf INTERFACE
    "$<BUILD_INTERFACE:INHAND_URDF_DIR=\"${PROJECT_SOURCE_DIR}/models/urdf\">"
    "$<INSTALL_INTERFACE:INHAND_URDF_DIR=\"$<INSTALL_PREFIX>/${CMAKE_INSTALL_DATADIR}/inhand/urdf\">")
endif()

# --- build settings for inhand's own programs (not exported) -------------------
if(INHAND_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_library(inhand_dev_flags INTERFACE)
target_compile_options(inhand_dev_flags INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>
  $<$<AND:$<CXX_COMPILER_ID:GNU,Clang>,$<BOOL:${INHAND_WARNINGS_AS_ERRORS}>>:-Werror>)
target_link_libraries(inhand_dev_flags INTERFACE inhand::inhand)

# Sanitizer builds of inhand's own programs (the CMakePresets.json preset
# "sanitize" sets this): AddressSanitizer + UndefinedBehaviorSanitizer, any
# report aborts the program so that a test fails.
option(INHAND_SANITIZE "Build inhand's tests and examples with ASan + UBSan (GCC/Clang)" OFF)
if(INHAND_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "INHAND_SANITIZE needs GCC or Clang (compiler: ${CMAKE_CXX_COMPILER_ID})")
  endif()
  set(_inhand_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(inhand_dev_flags INTERFACE ${_inhand_sanitize_flags})
  target_link_options(inhand_dev_flags INTERFACE ${_inhand_sanitize_flags})
endif()

if(INHAND_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  include(GoogleTest)
  include(${PROJECT_SOURCE_DIR}/cmake/inhandTesting.cmake)
endif()

# --- the simulator: sim/, target inhand::sim (optional: needs Simbody) ----------
# On by default when inhand is the top-level project and Simbody is found; OFF
# (or no Simbody) still builds the library's tutorials, tests and benchmarks.
if(INHAND_TOP_LEVEL)
  find_package(Simbody CONFIG QUIET)
endif()
if(INHAND_TOP_LEVEL AND Simbody_FOUND)
  set(_inhand_sim_default ON)
else()
  set(_inhand_sim_default OFF)
endif()
option(INHAND_BUILD_SIM "Build the Simbody simulator library inhand::sim (sim/, needs Simbody)" ${_inhand_sim_default})
if(INHAND_BUILD_SIM)
  if(NOT Simbody_FOUND)
    find_package(Simbody CONFIG REQUIRED)
  endif()
  add_subdirectory(sim)
endif()

if(INHAND_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(INHAND_BUILD_APPS AND TARGET inhand_sim)
  add_subdirectory(apps)
endif()
if(INHAND_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(INHAND_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# --- the Python modules: python/ (optional: needs pybind11) ---------------------
# On by default when inhand is the top-level project and pybind11 is found.
# pybind11 finds Python with CMake's FindPython, Debian's /usr/bin/python3 first.
set(PYBIND11_FINDPYTHON ON)
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)  # not the first python3 on PATH
endif()
if(INHAND_TOP_LEVEL)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(INHAND_TOP_LEVEL AND pybind11_FOUND)
  set(_inhand_python_default ON)
else()
  set(_inhand_python_default OFF)
endif()
option(INHAND_BUILD_PYTHON "Build the Python modules (python/, needs pybind11)" ${_inhand_python_default})
if(INHAND_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# --- API reference: Doxygen (target inhand_docs, docs/README.md as main page) ---
include(${PROJECT_SOURCE_DIR}/cmake/inhandDocs.cmake)

# --- install + export: find_package(inhand CONFIG) ------------------------------
if(INHAND_INSTALL)
  include(CMakePackageConfigHelpers)
  set(INHAND_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/inhand)
  install(DIRECTORY include/inhand DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS inhand EXPORT inhandTargets)
  install(EXPORT inhandTargets NAMESPACE inhand:: DESTINATION ${INHAND_CMAKE_DIR})
  install(FILES models/urdf/shadow_hand.urdf models/urdf/allegro_hand.urdf
    models/urdf/three_finger_hand.urdf
    DESTINATION ${CMAKE_INSTALL_DATADIR}/inhand/urdf)
  set(INHAND_URDF_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/inhand/urdf)
  if(INHAND_WITH_URDF)  # own export set: the config loads it only when urdfdom is found
    install(TARGETS inhand_urdf EXPORT inhandUrdfTargets)
    install(EXPORT inhandUrdfTargets NAMESPACE inhand:: DESTINATION ${INHAND_CMAKE_DIR})
  endif()
  configure_package_config_file(cmake/inhandConfig.cmake.in
    ${PROJECT_BINARY_DIR}/inhandConfig.cmake
    INSTALL_DESTINATION ${INHAND_CMAKE_DIR}
    PATH_VARS INHAND_URDF_INSTALL_DIR)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/inhandConfigVersion.cmake
    VERSION ${PROJECT_VERSION}
    COMPATIBILITY SameMajorVersion
    ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/inhandConfig.cmake ${PROJECT_BINARY_DIR}/inhandConfigVersion.cmake
    DESTINATION ${INHAND_CMAKE_DIR})
  # pkg-config: inhand.pc in share/pkgconfig, beside share/cmake/inhand; its prefix
  # is relative to the file's own place, so `cmake --install --prefix` anywhere works.
  if(IS_ABSOLUTE "${CMAKE_INSTALL_DATADIR}")
    set(INHAND_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  else()
    file(RELATIVE_PATH _inhand_pc_up /inhand_pc/${CMAKE_INSTALL_DATADIR}/pkgconfig /inhand_pc)
    set(INHAND_PC_PREFIX "\${pcfiledir}/${_inhand_pc_up}")
  endif()
  if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
    set(INHAND_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
  else()
    set(INHAND_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
  endif()
  configure_file(cmake/inhand.pc.in ${PROJECT_BINARY_DIR}/inhand.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/inhand.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)
endif()
