# The denoiser: unit tests on synthetic renders (run under ASan/UBSan), end-to-end tests
# of `helix denoise`, and a benchmark (not registered with ctest; run it by hand:
# build/<dir>/tests/denoise/denoise_bench).
helix_unit_test(denoise_tests denoise_test.cpp LIBS helix_denoise)
if(TARGET helix)
  helix_e2e_test(denoise_e2e_tests denoise_e2e_test.cpp LIBS helix_image)
endif()
if(HELIX_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(denoise_bench denoise_bench.cpp)
  target_link_libraries(denoise_bench PRIVATE helix_denoise benchmark::benchmark helix_options)
endif()
