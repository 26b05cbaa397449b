# denoise: NFOR (Bitterli et al. 2016), a feature-guided denoiser for Helix renders. Reads
# and writes helix::image::Image; multithreaded with TBB, bit-identical for any thread count.
add_library(helix_denoise
  inputs.cpp
  outliers.cpp
  nlm_weights.cpp
  feature_prefilter.cpp
  regression.cpp
  selection.cpp
  denoise.cpp
)
target_include_directories(helix_denoise PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(helix_denoise PUBLIC helix_image PRIVATE TBB::tbb helix_options)
target_compile_features(helix_denoise PUBLIC cxx_std_20)
# Lets GCC if-convert (and so vectorise) the float comparisons of the hot loops; it does
# not change any result (no trap is ever enabled), unlike -ffast-math, which is not used.
target_compile_options(helix_denoise PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-trapping-math>)
