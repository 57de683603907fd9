find_package(benchmark CONFIG REQUIRED)

add_executable(bench_kinematics bench_kinematics.cpp)
target_link_libraries(bench_kinematics PRIVATE inhand_dev_flags benchmark::benchmark)

if(INHAND_BUILD_TESTS)
  # Smoke test: each benchmark runs once, briefly; no time is asserted.
  add_test(NAME benchmark_smoke.kinematics COMMAND bench_kinematics --benchmark_min_time=0.001)
  set_tests_properties(benchmark_smoke.kinematics PROPERTIES LABELS benchmark_smoke)
endif()
