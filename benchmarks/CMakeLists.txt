find_package(benchmark CONFIG REQUIRED)

# One program per part of the library; bench_kdl puts KDL beside inhand.
# Every program counts heap allocations in its measured loops
# (tests/support/allocation_counter.hpp) and reports them as allocs_per_iter.
set(INHAND_BENCHMARKS kinematics ik control controller scaling)
foreach(name ${INHAND_BENCHMARKS})
  add_executable(bench_${name} bench_${name}.cpp)
  target_include_directories(bench_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(bench_${name} PRIVATE inhand_dev_flags benchmark::benchmark)
endforeach()
# The controller benchmark also replays inputs recorded on the tests' spring grasp.
find_package(GTest CONFIG REQUIRED)
target_link_libraries(bench_controller PRIVATE GTest::gtest)

find_package(orocos_kdl CONFIG QUIET)
if(orocos_kdl_FOUND)
  add_executable(bench_kdl bench_kdl.cpp)
  target_include_directories(bench_kdl PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_include_directories(bench_kdl SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(bench_kdl PRIVATE inhand_dev_flags benchmark::benchmark ${orocos_kdl_LIBRARIES})
  list(APPEND INHAND_BENCHMARKS kdl)
else()
  message(STATUS "inhand: KDL not found (Debian: liborocos-kdl-dev), bench_kdl not built")
endif()

# Real-time factor of the Simbody harness (needs the harness library).
if(TARGET inhand_sim)
  add_executable(bench_simulation bench_simulation.cpp)
  target_link_libraries(bench_simulation PRIVATE inhand_sim benchmark::benchmark)
  list(APPEND INHAND_BENCHMARKS simulation)
endif()

if(INHAND_BUILD_TESTS)
  # Smoke test: each benchmark runs once, briefly; no time is asserted.
  foreach(name ${INHAND_BENCHMARKS})
    set(_filter "")
    if(name STREQUAL "simulation")  # Simbody's whole experiments take ~10 s each: the hold ones only
      set(_filter "--benchmark_filter=-Experiment.*engine:0/object:[0-9]/task:1")
    endif()
    add_test(NAME benchmark_smoke.${name} COMMAND bench_${name} --benchmark_min_time=0.001 ${_filter})
    set_tests_properties(benchmark_smoke.${name} PROPERTIES LABELS benchmark_smoke)
  endforeach()
endif()
