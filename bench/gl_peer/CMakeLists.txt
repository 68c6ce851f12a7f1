# The benchmarks' peer: the same triangles through OSMesa's llvmpipe on one
# thread (bench/scanline, bench/zbuffer, bench/transparency link it).
if(TARGET gfx::headless)
    add_library(gfx_bench_gl_peer STATIC gl_peer.cpp)
    target_include_directories(gfx_bench_gl_peer PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(gfx_bench_gl_peer PUBLIC gfx::headless)
    gfx_target_warnings(gfx_bench_gl_peer)
endif()
