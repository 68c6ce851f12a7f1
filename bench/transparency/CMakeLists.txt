# bench-transparency: the transparency lab's soup through its given code and
# the solution, and through llvmpipe on one thread (built, not run by ctest).
if(TARGET solution-transparency-lib AND TARGET gfx_bench_gl_peer)
    add_executable(bench-transparency bench_transparency.cpp)
    target_link_libraries(bench-transparency PRIVATE solution-transparency-lib gfx_bench_gl_peer)
    gfx_target_warnings(bench-transparency)
    set_target_properties(bench-transparency PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endif()
