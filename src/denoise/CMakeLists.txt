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
