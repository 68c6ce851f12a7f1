# CUDA, enabled once for the whole project, and only when it is needed: a lab
# with CUDA code (a .cu file in labs/<lab>/) is among the labs being built.
# The grader configures every submission, so a configure that builds no such
# lab never looks for a CUDA compiler (check_language(CUDA) alone cost 5-7 s of
# an 8 s configure). Where it is needed, nvcc is found by find_program (cached)
# rather than check_language, and enable_language(CUDA) runs once per build
# folder (CMake caches what it finds).
#
# Sets GFX_HAVE_CUDA. Without nvcc the labs build their CPU paths only and
# configure says so in one line. Sanitizer builds leave CUDA out (they check
# the CPU path; the CUDA runtime and AddressSanitizer do not mix).
option(GFX_CUDA "Build the GPU paths of labs with CUDA code, where nvcc is found" ON)
# Explicit architectures: `native` fails at configure on machines without a GPU (CI).
# 75: the oldest that CUDA 13 supports (Turing); 90: Hopper (H100, H200).
set(GFX_CUDA_ARCHITECTURES "75;90" CACHE STRING "CUDA architectures of the GPU paths")

set(GFX_HAVE_CUDA OFF)
set(_gfx_cuda_labs "")
foreach(_dir IN LISTS _gfx_lab_dirs)
    get_filename_component(_lab "${_dir}" NAME)
    if(EXISTS "${_dir}/CMakeLists.txt" AND (NOT GFX_LABS OR _lab IN_LIST GFX_LABS))
        file(GLOB _cu "${_dir}/*.cu")
        if(_cu)
            list(APPEND _gfx_cuda_labs "${_lab}")
        endif()
    endif()
endforeach()

if(_gfx_cuda_labs AND GFX_CUDA AND NOT GFX_SANITIZE)
    find_program(GFX_NVCC nvcc HINTS ENV CUDACXX PATHS /usr/local/cuda/bin NO_CACHE)
    if(NOT GFX_NVCC AND CMAKE_CUDA_COMPILER)
        set(GFX_NVCC "${CMAKE_CUDA_COMPILER}")
    endif()
    if(GFX_NVCC)
        if(NOT CMAKE_CUDA_COMPILER)
            set(CMAKE_CUDA_COMPILER "${GFX_NVCC}" CACHE FILEPATH "CUDA compiler")
        endif()
        if(NOT CMAKE_CUDA_HOST_COMPILER)
            set(CMAKE_CUDA_HOST_COMPILER "${CMAKE_CXX_COMPILER}" CACHE FILEPATH "nvcc's host compiler")
        endif()
        set(CMAKE_CUDA_ARCHITECTURES "${GFX_CUDA_ARCHITECTURES}")
        if(GFX_CCACHE AND NOT CMAKE_CUDA_COMPILER_LAUNCHER)
            set(CMAKE_CUDA_COMPILER_LAUNCHER "${GFX_CCACHE}")
        endif()
        enable_language(CUDA)
        # C++20 as for the C++ code (the framework's headers use it). CMake
        # 3.25 does not know nvcc 13's C++20 flag, so it is told here.
        if(NOT CMAKE_CUDA20_STANDARD_COMPILE_OPTION)
            set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
            set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
        endif()
        # The system's include folder is the host compiler's own: named again
        # as -isystem (by imported targets) it breaks libstdc++'s #include_next.
        list(APPEND CMAKE_CUDA_IMPLICIT_INCLUDE_DIRECTORIES /usr/include)
        set(CMAKE_CUDA_STANDARD 20)
        set(CMAKE_CUDA_STANDARD_REQUIRED ON)
        set(CMAKE_CUDA_EXTENSIONS OFF)
        set(GFX_HAVE_CUDA ON)
    else()
        list(JOIN _gfx_cuda_labs ", " _names)
        list(APPEND GFX_LEFT_OUT "the GPU path of ${_names} (no nvcc in PATH, CUDACXX or /usr/local/cuda/bin): the CPU path is built")
    endif()
elseif(_gfx_cuda_labs AND GFX_SANITIZE)
    list(JOIN _gfx_cuda_labs ", " _names)
    list(APPEND GFX_LEFT_OUT "the GPU path of ${_names} (a sanitizer build checks the CPU path)")
elseif(_gfx_cuda_labs)
    list(JOIN _gfx_cuda_labs ", " _names)
    list(APPEND GFX_LEFT_OUT "the GPU path of ${_names} (GFX_CUDA=OFF): the CPU path is built")
endif()
