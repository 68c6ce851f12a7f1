# bench-scanline: the scanline lab's triangle soup through the framework's
# rasterizer (gfx/raster.h), the solution's and llvmpipe on one thread
# (built with the project, never run by ctest).
if(TARGET solution-scanline-lib AND TARGET gfx_bench_gl_peer)
    add_executable(bench-scanline soup_bench.cpp)
    target_link_libraries(bench-scanline PRIVATE solution-scanline-lib gfx_bench_gl_peer)
    gfx_target_warnings(bench-scanline)
    set_target_properties(bench-scanline PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endif()
