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
        # The same interop path offscreen, through EGL (no X server needed).
        if(TARGET gfx::headless AND GFX_HAVE_EGL)
            list(APPEND _julia_libraries gfx::headless)
            set(_julia_headless_interop 1)
        endif()
    else()
        list(APPEND _julia_sources window_interop_none.cpp)
    endif()
else()
    list(APPEND _julia_sources gpu_none.cpp window_interop_none.cpp)
endif()
gfx_add_lab(NAME julia MAIN main.cpp SOURCES ${_julia_sources} LIBRARIES ${_julia_libraries} Threads::Threads)
# The julia kernels' floating point on the GPU; the CPU path is untouched
# (bench/julia/README.md measures both). ieee: IEEE division and square root,
# the GPU's images of every scene match the CPU's (the distance scene's to the
# last step). fast: --use_fast_math, the volume kernel 1.5x and the direct
# march 1.4x faster on an H200, every julia-scene case (those the GPU renders)
# still within its tolerance, but approximate division returns 0 past 2^126
# and denormals flush, so the distance scene's stress cases would differ.
set(GFX_JULIA_CUDA_MATH "ieee" CACHE STRING "The julia lab's CUDA floating point: ieee or fast")
set_property(CACHE GFX_JULIA_CUDA_MATH PROPERTY STRINGS ieee fast)
if(GFX_JULIA_CUDA_MATH STREQUAL "fast")
    set(_julia_math_flags --use_fast_math)
elseif(GFX_JULIA_CUDA_MATH STREQUAL "ieee")
    set(_julia_math_flags "")
else()
    message(FATAL_ERROR "gfxlabs: GFX_JULIA_CUDA_MATH=${GFX_JULIA_CUDA_MATH}: expected ieee or fast")
endif()
set(GFX_JULIA_CUDA_MATH_FLAGS "${_julia_math_flags}" CACHE INTERNAL "nvcc flags of GFX_JULIA_CUDA_MATH")
foreach(variant lab solution)
    if(TARGET ${variant}-julia-lib AND GFX_HAVE_CUDA)
        # nvcc: host-side warnings as for C++ code; relaxed constexpr for the
        # task-name table that device stubs look up; GLM's defaulted members
        # carry __host__ __device__, which nvcc notes (20012) in every file.
        target_compile_options(${variant}-julia-lib PRIVATE
            $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -Xcompiler=-Wall,-Wextra -diag-suppress=20012>
            "$<$<COMPILE_LANGUAGE:CUDA>:${_julia_math_flags}>")
        target_compile_definitions(${variant}-julia-lib PUBLIC GFX_JULIA_CUDA=1)
        if(_julia_headless_interop)
            target_compile_definitions(${variant}-julia-lib PRIVATE JULIA_HEADLESS_INTEROP=1)
        endif()
        # The binaries and tests that link this library are C++ targets: they
        # need the CUDA runtime's folder that nvcc itself would have used.
        set(_julia_cuda_lib_dirs ${CMAKE_CUDA_HOST_IMPLICIT_LINK_DIRECTORIES})
        list(FILTER _julia_cuda_lib_dirs EXCLUDE REGEX "stubs")
        target_link_directories(${variant}-julia-lib PUBLIC ${_julia_cuda_lib_dirs})
    endif()
endforeach()
