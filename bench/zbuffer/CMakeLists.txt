# bench-zbuffer: the zbuffer lab's soup through its given rasterizer and the
# solution's depth test, and through llvmpipe on one thread (built, not run by ctest).
if(TARGET solution-zbuffer-lib AND TARGET gfx_bench_gl_peer)
    add_executable(bench-zbuffer bench_zbuffer.cpp)
    target_link_libraries(bench-zbuffer PRIVATE solution-zbuffer-lib gfx_bench_gl_peer)
    gfx_target_warnings(bench-zbuffer)
    set_target_properties(bench-zbuffer PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endif()
