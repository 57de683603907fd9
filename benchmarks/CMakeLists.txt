find_package(benchmark CONFIG REQUIRED)

foreach(name kinematics ik controller)
  add_executable(bench_${name} bench_${name}.cpp)
  target_link_libraries(bench_${name} PRIVATE inhand_dev_flags benchmark::benchmark)
  if(INHAND_BUILD_TESTS)
    # Smoke test: each benchmark runs once, briefly; no time is asserted.
    add_test(NAME benchmark_smoke.${name} COMMAND bench_${name} --benchmark_min_time=0.001)
    set_tests_properties(benchmark_smoke.${name} PROPERTIES LABELS benchmark_smoke)
  endif()
endforeach()
# The controller benchmark replays inputs recorded on the tests' spring grasp.
find_package(GTest CONFIG REQUIRED)
target_include_directories(bench_controller PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(bench_controller PRIVATE GTest::gtest)

# Real-time factor of the Simbody harness (needs the harness library).
if(TARGET inhand_sim)
  add_executable(bench_simulation bench_simulation.cpp)
  target_link_libraries(bench_simulation PRIVATE inhand_sim benchmark::benchmark)
  if(INHAND_BUILD_TESTS)
    add_test(NAME benchmark_smoke.simulation COMMAND bench_simulation --benchmark_min_time=0.001)
    set_tests_properties(benchmark_smoke.simulation PROPERTIES LABELS benchmark_smoke)
  endif()
endif()
