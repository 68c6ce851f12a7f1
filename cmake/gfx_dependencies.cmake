# Every dependency is a Debian 12 package (tools/setup.sh installs them).
# Required ones stop configure with the package to install; optional ones
# (GLFW, OSMesa, EGL, CUDA) are left out with one line saying why.
find_package(PkgConfig REQUIRED)
find_package(glm CONFIG REQUIRED)            # libglm-dev
find_package(fmt CONFIG REQUIRED)            # libfmt-dev
find_package(nlohmann_json CONFIG REQUIRED)  # nlohmann-json3-dev
find_package(CLI11 CONFIG REQUIRED)          # libcli11-dev
find_package(tomlplusplus CONFIG REQUIRED)   # libtomlplusplus-dev
find_package(tinyobjloader CONFIG REQUIRED)  # libtinyobjloader-dev
find_package(Threads REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)  # libstb-dev
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)  # libopenexr-dev

set(GFX_LEFT_OUT "")
find_package(glfw3 CONFIG QUIET)             # libglfw3-dev
find_package(OpenGL QUIET COMPONENTS OpenGL EGL)
pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)  # libosmesa6-dev

if(glfw3_FOUND AND TARGET OpenGL::OpenGL)
    set(GFX_HAVE_GLFW ON)
else()
    set(GFX_HAVE_GLFW OFF)
    list(APPEND GFX_LEFT_OUT "the --window viewer (GLFW or OpenGL not found: apt-get install libglfw3-dev libgl-dev)")
endif()
if(OSMESA_FOUND)
    set(GFX_HAVE_OSMESA ON)
else()
    set(GFX_HAVE_OSMESA OFF)
endif()
if(TARGET OpenGL::EGL)
    set(GFX_HAVE_EGL ON)
else()
    set(GFX_HAVE_EGL OFF)
endif()
if(NOT GFX_HAVE_OSMESA AND NOT GFX_HAVE_EGL)
    list(APPEND GFX_LEFT_OUT "headless OpenGL (neither OSMesa nor EGL found: apt-get install libosmesa6-dev libegl-dev)")
elseif(NOT GFX_HAVE_OSMESA)
    list(APPEND GFX_LEFT_OUT "OSMesa (not found; headless OpenGL uses EGL surfaceless instead)")
endif()
# CUDA: cmake/gfx_cuda.cmake, only where a lab with CUDA code is built.
