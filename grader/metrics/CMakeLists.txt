# gfx_metrics: the image comparison (compare.h: every metric of a student
# image against its reference; FLIP, SSIM, the separable filters under them).
# It depends on the framework's images alone, not on the rest of the grader,
# so that tools and tests can use it by itself (bench/diff).
add_library(gfx_metrics STATIC compare.cpp convolve.cpp flip.cpp ssim.cpp)
# Included from the grader's root: #include "metrics/compare.h".
target_include_directories(gfx_metrics PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(gfx_metrics PUBLIC gfx::framework PRIVATE fmt::fmt)
gfx_target_warnings(gfx_metrics)
# The comparison's 32- and 64-byte vectors never cross a call that is not
# inlined (simd.h), so GCC's note on their calling convention (changed in
# GCC 4.6) does not apply.
target_compile_options(gfx_metrics PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)
