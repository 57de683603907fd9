# The unit tests of the library (GoogleTest, inhand_add_test from
# cmake/inhandTesting.cmake); the simulator's tests are in sim/tests/.
inhand_add_test(test_core core/test_pose.cpp core/test_bounded_array.cpp core/test_status.cpp)
inhand_add_test(test_math math/test_ldlt.cpp math/test_eigen3x3.cpp math/test_svd.cpp math/test_box_qp.cpp)
inhand_add_test(test_kinematics kinematics/test_kinematics.cpp kinematics/test_hand_model.cpp kinematics/test_actuation.cpp)
inhand_add_test(test_ik ik/test_wdls.cpp ik/test_hand_ik.cpp)
# control/test_instantiation.cpp instantiates every member of every stage for
# each scalar and sizing: a compile-time check, and the slowest TU to build
# under the sanitizers (~200 s of the sanitize build's ~19 CPU minutes), so
# the sanitize build leaves it out.
set(_instantiation control/test_instantiation.cpp)
if(INHAND_SANITIZE)
  set(_instantiation)
endif()
inhand_add_test(test_control control/test_control_parts.cpp control/test_controller.cpp
  control/test_measurement_validation.cpp control/test_slip_estimation.cpp control/test_grip_adaptation.cpp
  control/test_load_compensation.cpp control/test_rigid_motion_rejection.cpp control/test_command_limits.cpp
  control/test_grasp_forces.cpp control/test_contact_velocities.cpp control/test_hand_monitor.cpp
  ${_instantiation} control/test_controller_ownership.cpp control/test_controller_defaults.cpp
  control/test_object_estimation.cpp)

# Cross-check against KDL (test-only dependency, Debian liborocos-kdl-dev).
find_package(orocos_kdl CONFIG REQUIRED)
inhand_add_test(test_kdl_crosscheck ik/test_kdl_crosscheck.cpp)
target_include_directories(test_kdl_crosscheck SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(test_kdl_crosscheck PRIVATE ${orocos_kdl_LIBRARIES})

# Separate program: EIGEN_RUNTIME_NO_MALLOC changes Eigen's inline functions, so
# it must not share a binary with translation units built without it.
inhand_add_test(test_no_allocation kinematics/test_no_allocation.cpp)
target_compile_definitions(test_no_allocation PRIVATE EIGEN_RUNTIME_NO_MALLOC)

# ThreadSanitizer: controllers on their own threads sharing one const model.
# Its own program (instrumented code must not share a binary with the rest);
# built only where the compiler can build and run a sanitized program, and not
# in the ASan build (INHAND_SANITIZE: the two sanitizers do not combine).
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS -fsanitize=thread)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=thread)
check_cxx_source_runs("int main() { return 0; }" INHAND_HAVE_TSAN)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
option(INHAND_TEST_THREADS "Build the ThreadSanitizer test of controllers on several threads" ${INHAND_HAVE_TSAN})
if(INHAND_TEST_THREADS AND INHAND_HAVE_TSAN AND NOT INHAND_SANITIZE)
  find_package(Threads REQUIRED)
  inhand_add_test(test_threads control/test_threads.cpp)
  target_compile_options(test_threads PRIVATE -fsanitize=thread)
  target_link_options(test_threads PRIVATE -fsanitize=thread)
  target_link_libraries(test_threads PRIVATE Threads::Threads)
endif()

# --- every public header compiles on its own -----------------------------------
file(GLOB_RECURSE INHAND_PUBLIC_HEADERS CONFIGURE_DEPENDS
  RELATIVE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/include/inhand/*.hpp)
# include/inhand/io/ needs urdfdom: checked on its own below, not with Eigen alone.
set(INHAND_IO_HEADERS ${INHAND_PUBLIC_HEADERS})
list(FILTER INHAND_PUBLIC_HEADERS EXCLUDE REGEX "^inhand/io/")
list(FILTER INHAND_IO_HEADERS INCLUDE REGEX "^inhand/io/")
# inhand_header_check(target headers libraries): one translation unit per header
# that includes only it, compiled as the object library <target>.
function(inhand_header_check target headers)
  set(tus)
  foreach(header IN LISTS headers)
    string(MAKE_C_IDENTIFIER ${header} tu_name)
    set(tu ${CMAKE_CURRENT_BINARY_DIR}/${target}/${tu_name}.cpp)
    file(CONFIGURE OUTPUT ${tu} CONTENT "#include <${header}>\n// ${header} compiles on its own.\n")
    list(APPEND tus ${tu})
  endforeach()
  add_library(${target} OBJECT ${tus})
  target_link_libraries(${target} PRIVATE inhand_dev_flags ${ARGN})
endfunction()

if(INHAND_HEADER_CHECK)
  inhand_header_check(inhand_header_check "${INHAND_PUBLIC_HEADERS}")
  # Build the header check whenever the tests are built.
  add_dependencies(test_core inhand_header_check)
endif()

# --- URDF loading (optional, needs urdfdom): tests and the io header check -------
if(TARGET inhand_urdf)
  inhand_add_test(test_urdf LABEL unit io/test_urdf.cpp)
  target_link_libraries(test_urdf PRIVATE inhand::urdf)
  if(INHAND_HEADER_CHECK)
    inhand_header_check(inhand_io_header_check "${INHAND_IO_HEADERS}" inhand::urdf)
    add_dependencies(test_urdf inhand_io_header_check)
  endif()
endif()

# --- packaging: install + find_package, pkg-config, add_subdirectory, FetchContent --
find_program(INHAND_PKG_CONFIG NAMES pkg-config pkgconf)
add_test(NAME packaging.consumers
  COMMAND ${CMAKE_COMMAND}
    -DINHAND_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/packaging
    -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DPKG_CONFIG_EXECUTABLE=${INHAND_PKG_CONFIG}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/run_packaging_test.cmake)
set_tests_properties(packaging.consumers PROPERTIES LABELS packaging TIMEOUT 900 COST 500)

# --- the fuzz target on step(): corpus replay (and the libFuzzer build) ---------
add_subdirectory(fuzz)

# --- without the simulator (INHAND_BUILD_SIM=OFF, e.g. the sanitize preset) -------
# Nothing built here compiles against or links Simbody.
if(NOT TARGET inhand_sim)
  add_test(NAME build.without_simulator
           COMMAND bash -c "! grep -rilE 'simbody|simtk' --include=flags.make --include=link.txt '${PROJECT_BINARY_DIR}'")
  set_tests_properties(build.without_simulator PROPERTIES LABELS unit)
endif()

# --- style: every C++ file is clang-formatted (.clang-format, clang-format-14) --
add_test(NAME style.clang_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
set_tests_properties(style.clang_format PROPERTIES LABELS style TIMEOUT 300)
