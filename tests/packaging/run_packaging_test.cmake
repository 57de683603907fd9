# Proves the package works for a consumer four ways:
#  1. configure inhand alone, install it into a temporary prefix, then build and
#     run a consumer project that calls find_package(inhand CONFIG REQUIRED);
#  2. compile and run a consumer with the flags of `pkg-config --cflags inhand`
#     against that prefix (PKG_CONFIG_PATH set to it);
#  3. build and run a consumer that pulls inhand in with add_subdirectory (and
#     checks that inhand's tests/examples/benchmarks/docs stay off there);
#  4. the same through FetchContent (SOURCE_DIR: the local tree, no network).
# Every way checks the version: the installed inhandConfigVersion.cmake, inhand.pc,
# the CMake variable inhand_VERSION and inhand::kVersionString all equal the
# number in include/inhand/version.hpp.
# Usage: cmake -DINHAND_SOURCE_DIR=... -DWORK_DIR=... [-DCMAKE_CXX_COMPILER=...]
#        [-DPKG_CONFIG_EXECUTABLE=...] -P run_packaging_test.cmake

cmake_policy(VERSION 3.16)  # the installed version file's if(TRUE) needs CMP0012

foreach(var INHAND_SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_packaging_test.cmake: pass -D${var}=...")
  endif()
endforeach()

set(compiler_arg)
if(DEFINED CMAKE_CXX_COMPILER)
  set(compiler_arg -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
endif()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "packaging test: ${what} failed (${rc})\n${out}\n${err}")
  endif()
  message(STATUS "packaging test: ${what}: ok")
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(consumer_src ${INHAND_SOURCE_DIR}/tests/packaging/consumer)

# The version, from its one place.
file(STRINGS ${INHAND_SOURCE_DIR}/include/inhand/version.hpp version_lines
  REGEX "^#define INHAND_VERSION_(MAJOR|MINOR|PATCH) +[0-9]+$")
set(version)
foreach(part MAJOR MINOR PATCH)
  string(REGEX MATCH "INHAND_VERSION_${part} +([0-9]+)" match "${version_lines}")
  if(NOT match)
    message(FATAL_ERROR "packaging test: INHAND_VERSION_${part} not found in version.hpp")
  endif()
  list(APPEND version ${CMAKE_MATCH_1})
endforeach()
list(JOIN version "." version)
message(STATUS "packaging test: version.hpp says ${version}")

# 1. install, then find_package
run_step("configure inhand" ${CMAKE_COMMAND} -S ${INHAND_SOURCE_DIR} -B ${WORK_DIR}/inhand-build
  ${compiler_arg} -DINHAND_BUILD_TESTS=OFF -DINHAND_BUILD_EXAMPLES=OFF -DINHAND_BUILD_BENCHMARKS=OFF
  -DINHAND_BUILD_SIM=OFF -DINHAND_BUILD_APPS=OFF -DINHAND_BUILD_PYTHON=OFF
  -DINHAND_INSTALL=ON -DCMAKE_INSTALL_PREFIX=${prefix})
run_step("install inhand" ${CMAKE_COMMAND} --install ${WORK_DIR}/inhand-build)
if(NOT EXISTS ${prefix}/include/inhand/inhand.hpp)
  message(FATAL_ERROR "packaging test: headers were not installed")
endif()
# The installed version file answers for the version of version.hpp (and no other).
set(PACKAGE_FIND_VERSION ${version})
string(REPLACE "." ";" version_parts "${version}")
list(GET version_parts 0 PACKAGE_FIND_VERSION_MAJOR)
list(GET version_parts 1 PACKAGE_FIND_VERSION_MINOR)
list(GET version_parts 2 PACKAGE_FIND_VERSION_PATCH)
set(PACKAGE_FIND_VERSION_COUNT 3)
include(${prefix}/share/cmake/inhand/inhandConfigVersion.cmake)
if(NOT PACKAGE_VERSION STREQUAL version OR NOT PACKAGE_VERSION_EXACT)
  message(FATAL_ERROR "packaging test: installed inhandConfigVersion.cmake says '${PACKAGE_VERSION}', "
    "version.hpp says '${version}'")
endif()
message(STATUS "packaging test: installed inhandConfigVersion.cmake reports ${PACKAGE_VERSION}: ok")

run_step("configure find_package consumer" ${CMAKE_COMMAND} -S ${consumer_src} -B ${WORK_DIR}/consumer-build
  ${compiler_arg} -DCMAKE_PREFIX_PATH=${prefix} -DINHAND_CONSUMER_MODE=find_package
  -DINHAND_EXPECTED_VERSION=${version})
run_step("build find_package consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer-build)
run_step("run find_package consumer" ${WORK_DIR}/consumer-build/inhand_consumer)
run_step("run find_package real-time loop" ${WORK_DIR}/consumer-build/inhand_realtime_loop)

# 2. pkg-config against the prefix (a plain Makefile user's way)
if(NOT PKG_CONFIG_EXECUTABLE)
  find_program(PKG_CONFIG_EXECUTABLE NAMES pkg-config pkgconf)
endif()
if(NOT PKG_CONFIG_EXECUTABLE)
  message(FATAL_ERROR "packaging test: pkg-config not found (Debian: apt-get install pkgconf; scripts/setup.sh does)")
endif()
set(pc_file ${prefix}/share/pkgconfig/inhand.pc)
if(NOT EXISTS ${pc_file})
  message(FATAL_ERROR "packaging test: ${pc_file} was not installed")
endif()
set(ENV{PKG_CONFIG_PATH} ${prefix}/share/pkgconfig)
function(pkg_config out)
  execute_process(COMMAND ${PKG_CONFIG_EXECUTABLE} ${ARGN} inhand RESULT_VARIABLE rc
    OUTPUT_VARIABLE value ERROR_VARIABLE err OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "packaging test: pkg-config ${ARGN} inhand failed (${rc}): ${err}")
  endif()
  set(${out} "${value}" PARENT_SCOPE)
endfunction()
pkg_config(pc_version --modversion)
if(NOT pc_version STREQUAL version)
  message(FATAL_ERROR "packaging test: inhand.pc says version '${pc_version}', version.hpp '${version}'")
endif()
pkg_config(pc_std --variable=cxx_standard)
pkg_config(pc_cflags --cflags)
message(STATUS "packaging test: pkg-config inhand ${pc_version}, --cflags: ${pc_cflags}")
separate_arguments(pc_cflags_list UNIX_COMMAND "${pc_cflags}")
# The include directory must be the prefix's (and resolve to the installed headers).
set(pc_include_ok FALSE)
foreach(flag IN LISTS pc_cflags_list)
  if(flag MATCHES "^-I(.+)$")
    get_filename_component(inc "${CMAKE_MATCH_1}" REALPATH)
    get_filename_component(expected_inc "${prefix}/include" REALPATH)
    if(inc STREQUAL expected_inc AND EXISTS "${inc}/inhand/inhand.hpp")
      set(pc_include_ok TRUE)
    endif()
  endif()
endforeach()
if(NOT pc_include_ok)
  message(FATAL_ERROR "packaging test: pkg-config --cflags has no -I of ${prefix}/include: '${pc_cflags}'")
endif()
if(DEFINED CMAKE_CXX_COMPILER)
  set(cxx ${CMAKE_CXX_COMPILER})
else()
  find_program(cxx NAMES c++ g++ clang++ REQUIRED)
endif()
file(MAKE_DIRECTORY ${WORK_DIR}/pkgconfig-build)
# Eigen comes in by -I (not -isystem) this way, so its own GCC warnings would
# break -Werror: warnings on, not errors (the CMake consumers above use -Werror).
run_step("compile pkg-config consumer" ${cxx} -std=c++${pc_std} -O1 -Wall -Wextra -Wpedantic ${pc_cflags_list}
  -DINHAND_EXPECTED_VERSION="${version}"
  ${consumer_src}/main.cpp -o ${WORK_DIR}/pkgconfig-build/inhand_consumer)
run_step("run pkg-config consumer" ${WORK_DIR}/pkgconfig-build/inhand_consumer)

# 3. add_subdirectory, 4. FetchContent
foreach(mode add_subdirectory fetch_content)
  run_step("configure ${mode} consumer" ${CMAKE_COMMAND} -S ${consumer_src} -B ${WORK_DIR}/${mode}-build
    ${compiler_arg} -DINHAND_CONSUMER_MODE=${mode} -DINHAND_SOURCE_DIR=${INHAND_SOURCE_DIR}
    -DINHAND_EXPECTED_VERSION=${version})
  run_step("build ${mode} consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/${mode}-build)
  run_step("run ${mode} consumer" ${WORK_DIR}/${mode}-build/inhand_consumer)
endforeach()
