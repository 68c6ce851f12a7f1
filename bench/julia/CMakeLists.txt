# bench-julia: the julia lab's GPU timings against their floors (built where CUDA
# is; run on a GPU machine: bench/julia/run_on_gpu.sh). Not run by ctest.
if(GFX_HAVE_CUDA AND TARGET solution-julia-lib)
    add_executable(bench-julia bench_julia.cu)
    target_link_libraries(bench-julia PRIVATE solution-julia-lib nlohmann_json::nlohmann_json)
    target_compile_options(bench-julia PRIVATE --expt-relaxed-constexpr -diag-suppress=20012
                           ${GFX_JULIA_CUDA_MATH_FLAGS})  # labs/julia/CMakeLists.txt's GFX_JULIA_CUDA_MATH
    set_target_properties(bench-julia PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endif()
