cmake_minimum_required(VERSION 3.25)
project(gfxlabs LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The labs to declare (each folder with a CMakeLists.txt) and their solutions.
set(GFX_LABS_ROOT "${CMAKE_SOURCE_DIR}/labs" CACHE PATH "Folder of the labs' given code")
set(GFX_SOLUTIONS_ROOT "${CMAKE_SOURCE_DIR}/solutions" CACHE PATH "Folder of the labs' solutions")
# Where the student variant's files come from: a tree laid out like labs/.
set(GFX_SUBMISSION_DIR "${CMAKE_SOURCE_DIR}/labs" CACHE PATH
    "Tree laid out like labs/ whose student files build the lab-<name> targets")
# Which labs to build (empty: all; "none": none). The grader builds only what it grades.
set(GFX_LABS "" CACHE STRING "Semicolon-separated labs to build; empty builds all")
find_program(GFX_CCACHE ccache)
if(GFX_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    # The grader builds every submission in its own tree: ccache shares the
    # framework's objects between them.
    set(CMAKE_CXX_COMPILER_LAUNCHER "${GFX_CCACHE}")
endif()
# mold links an executable in a fraction of ld.bfd's time (0.7 s against 3.7 s
# wall for test-pipeline, on a loaded 2-core machine), and the test suite links
# some sixty of them in each of its builds; the grader links every submission.
option(GFX_MOLD "Link with mold where it is installed" ON)
find_program(GFX_MOLD_PROGRAM mold)
if(GFX_MOLD AND GFX_MOLD_PROGRAM)
    include(CheckLinkerFlag)
    check_linker_flag(CXX "-fuse-ld=mold" GFX_LINKER_MOLD_WORKS)
    if(GFX_LINKER_MOLD_WORKS)
        # Not for nvcc's links (bench-julia): it does not take the flag.
        add_link_options($<$<LINK_LANGUAGE:CXX>:-fuse-ld=mold> $<$<LINK_LANGUAGE:C>:-fuse-ld=mold>)
    endif()
endif()
option(GFX_BUILD_TESTS "Build the test suite" ON)
option(GFX_BUILD_GRADER "Build gfx-grade" ON)
if(EXISTS "${GFX_SOLUTIONS_ROOT}")
    set(_gfx_have_solutions ON)
else()
    set(_gfx_have_solutions OFF)
endif()
option(GFX_BUILD_SOLUTIONS "Build the solution-<name> variants" ${_gfx_have_solutions})
if(GFX_BUILD_SOLUTIONS AND NOT EXISTS "${GFX_SOLUTIONS_ROOT}")
    message(STATUS "gfxlabs: no solutions/ folder (a student release): building student variants only")
    set(GFX_BUILD_SOLUTIONS OFF CACHE BOOL "" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_SOURCE_DIR}/cmake")
include(gfx_warnings)
include(gfx_dependencies)
include(gfx_lab)

file(GLOB _gfx_lab_dirs LIST_DIRECTORIES true "${GFX_LABS_ROOT}/*")
list(SORT _gfx_lab_dirs)
include(gfx_cuda)  # after the lab list: CUDA only where a lab being built has CUDA code

# The grader compiles the labs' given code once (trusted, from its own copy)
# and points every submission's build at it: a submission then compiles its
# student files alone. gfx-given builds the given code of the declared labs.
set(GFX_PREBUILT_GIVEN "" CACHE PATH
    "A build folder of this same labs root whose gfx-given target was built: link its labs' given code")
add_custom_target(gfx-given)
add_subdirectory(framework)
foreach(_dir IN LISTS _gfx_lab_dirs)
    get_filename_component(_lab "${_dir}" NAME)
    if(EXISTS "${_dir}/CMakeLists.txt" AND (NOT GFX_LABS OR _lab IN_LIST GFX_LABS))
        add_subdirectory("${_dir}" "${CMAKE_BINARY_DIR}/labs/${_lab}")
    endif()
endforeach()
# The image metrics (gfx_metrics) stand on the framework alone: the grader
# links them, and their tests build without the grader (the clang and scalar
# CI legs configure with GFX_BUILD_GRADER=OFF).
if((GFX_BUILD_GRADER OR GFX_BUILD_TESTS) AND EXISTS "${CMAKE_SOURCE_DIR}/grader/metrics/CMakeLists.txt")
    add_subdirectory(grader/metrics)
endif()
if(GFX_BUILD_GRADER AND EXISTS "${CMAKE_SOURCE_DIR}/grader/CMakeLists.txt")
    add_subdirectory(grader)
endif()
if(GFX_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
    if(EXISTS "${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt")
        add_subdirectory(bench)
    endif()
endif()
