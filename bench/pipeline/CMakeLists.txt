# bench-pipeline: the solution's PhongShadedFP on the Balls against OSMesa's llvmpipe (one thread
# and its default) and softpipe with the equivalent GLSL shader (built, not run by ctest).
if(TARGET solution-pipeline-lib)
    add_executable(bench-pipeline bench_pipeline.cpp)
    target_link_libraries(bench-pipeline PRIVATE solution-pipeline-lib)
    gfx_target_warnings(bench-pipeline)
    set_target_properties(bench-pipeline PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endif()
