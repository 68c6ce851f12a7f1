# The grader's image comparison, timed against ImageMagick and OpenImageIO.
# gfx-diff: `gfx-grade diff` as its own binary (same code, run_diff), so the
# comparison can be used and timed without the rest of the grader.
# gfx-diff-bench: times each metric of compare.h on a synthetic pair.
# run.sh times gfx-diff against ImageMagick `compare` and OpenImageIO `idiff`.
if(NOT TARGET gfx_grader_lib)
    return()  # the grader is not built (GFX_BUILD_GRADER=OFF)
endif()

add_executable(gfx-diff gfx_diff.cpp)
target_link_libraries(gfx-diff PRIVATE gfx_grader_lib)
gfx_target_warnings(gfx-diff)

add_executable(gfx-diff-bench diff_bench.cpp)
target_link_libraries(gfx-diff-bench PRIVATE gfx_metrics)
gfx_target_warnings(gfx-diff-bench)
set_target_properties(gfx-diff gfx-diff-bench PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
