# bench-hdr: the solution's tone mapping with glow of a 4096 x 2048 image against a plain copy
# of the same bytes, in one run, single-threaded (built, not run by ctest).
if(TARGET solution-hdr-lib)
    add_executable(bench-hdr bench_hdr.cpp)
    target_link_libraries(bench-hdr PRIVATE solution-hdr-lib)
    gfx_target_warnings(bench-hdr)
    set_target_properties(bench-hdr PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endif()
