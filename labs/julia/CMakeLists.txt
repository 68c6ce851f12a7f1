# The julia lab: quaternion Julia sets by sphere tracing, on the GPU with CUDA
# and on the CPU through the same functions. Student files (lab.toml):
# julia.h (device functions, compiled for both) and julia_host.cu (the CUDA
# host code, built only where CUDA is: cmake/gfx_cuda.cmake).
set(_julia_sources cpu_render.cpp scenes.cpp julia_sweep.cpp)
set(_julia_libraries "")
if(GFX_HAVE_CUDA)
    list(APPEND _julia_sources gpu_common.cu)
    if(GFX_HAVE_GLFW)
        list(APPEND _julia_sources window_interop.cu)
        list(APPEND _julia_libraries glfw OpenGL::OpenGL)
    else()
        list(APPEND _julia_sources window_interop_none.cpp)
    endif()
else()
    list(APPEND _julia_sources gpu_none.cpp window_interop_none.cpp)
endif()
gfx_add_lab(NAME julia MAIN main.cpp SOURCES ${_julia_sources} LIBRARIES ${_julia_libraries} Threads::Threads)
foreach(variant lab solution)
    if(TARGET ${variant}-julia-lib AND GFX_HAVE_CUDA)
        # nvcc: host-side warnings as for C++ code; relaxed constexpr for the
        # task-name table that device stubs look up; GLM's defaulted members
        # carry __host__ __device__, which nvcc notes (20012) in every file.
        target_compile_options(${variant}-julia-lib PRIVATE
            $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -Xcompiler=-Wall,-Wextra -diag-suppress=20012>)
        target_compile_definitions(${variant}-julia-lib PUBLIC GFX_JULIA_CUDA=1)
        # The binaries and tests that link this library are C++ targets: they
        # need the CUDA runtime's folder that nvcc itself would have used.
        set(_julia_cuda_lib_dirs ${CMAKE_CUDA_HOST_IMPLICIT_LINK_DIRECTORIES})
        list(FILTER _julia_cuda_lib_dirs EXCLUDE REGEX "stubs")
        target_link_directories(${variant}-julia-lib PUBLIC ${_julia_cuda_lib_dirs})
    endif()
endforeach()
