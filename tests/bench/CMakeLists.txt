# Benchmarks (Google Benchmark). Not registered with ctest: run the executables by hand,
# e.g. build/<dir>/tests/bench/render_bench --benchmark_counters_tabular=true
if(HELIX_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  if(TARGET helix_render)
    add_executable(render_bench render_bench.cpp)
    target_link_libraries(render_bench PRIVATE helix_render benchmark::benchmark helix_options)
  endif()
endif()

# The side-by-side benchmark against Blender Cycles (side_by_side/README.md). Label
# `benchmark`: `make test` (ctest -LE benchmark) leaves it out; run it with
# `ctest -L benchmark -V` or `make bench-cycles`. Without Blender it prints
# "skipped: blender not found", which ctest reports as skipped.
if(TARGET helix)
  add_test(NAME side_by_side_cycles
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/side_by_side/side_by_side.py --helix $<TARGET_FILE:helix>
            --out ${CMAKE_CURRENT_BINARY_DIR}/side_by_side --reuse-refs)
  set_tests_properties(side_by_side_cycles PROPERTIES
    LABELS benchmark TIMEOUT 7200 RUN_SERIAL TRUE SKIP_REGULAR_EXPRESSION "skipped: ")
endif()
