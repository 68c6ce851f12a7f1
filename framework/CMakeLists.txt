# gfx::framework: the shared library every lab links (docs/design.md, "The layers").
set(GFX_FRAMEWORK_SOURCES
    src/app.cpp
    src/files.cpp
    src/image.cpp
    src/image_exr.cpp
    src/manifest.cpp
    src/scene.cpp
    src/sweep.cpp
    src/todo.cpp
)
foreach(optional mesh camera)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/${optional}.cpp")
        list(APPEND GFX_FRAMEWORK_SOURCES src/${optional}.cpp)
    endif()
endforeach()
if(GFX_HAVE_GLFW AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/window.cpp")
    list(APPEND GFX_FRAMEWORK_SOURCES src/window.cpp)
else()
    list(APPEND GFX_FRAMEWORK_SOURCES src/window_none.cpp)
endif()

set(GFX_PREBUILT_FRAMEWORK "" CACHE FILEPATH
    "A libgfx_framework.a built from this same tree: link it instead of compiling the framework")
set(_gfx_framework_private_deps PkgConfig::STB PkgConfig::OPENEXR CLI11::CLI11 nlohmann_json::nlohmann_json
    tomlplusplus::tomlplusplus tinyobjloader::tinyobjloader Threads::Threads)
set(_gfx_with_window OFF)
if(GFX_HAVE_GLFW AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/window.cpp")
    set(_gfx_with_window ON)
    list(APPEND _gfx_framework_private_deps glfw OpenGL::OpenGL)
endif()

if(GFX_PREBUILT_FRAMEWORK)
    # The grader builds many submissions against one framework: it compiles
    # the framework once (trusted) and each submission's build links it.
    # It gives its users what the library target below gives them, so that
    # their compile commands are the ones a build of this tree runs (and
    # ccache has from it): its folder as -I, not as an imported target's
    # -isystem (SYSTEM OFF), and its private dependencies for the link alone
    # (LINK_ONLY: none of their include folders or macros).
    list(TRANSFORM _gfx_framework_private_deps REPLACE "(.+)" "$<LINK_ONLY:\\1>" OUTPUT_VARIABLE _gfx_link_only)
    add_library(gfx_framework STATIC IMPORTED GLOBAL)
    set_target_properties(gfx_framework PROPERTIES
        IMPORTED_LOCATION "${GFX_PREBUILT_FRAMEWORK}"
        SYSTEM OFF
        INTERFACE_INCLUDE_DIRECTORIES "${CMAKE_CURRENT_SOURCE_DIR}/include"
        INTERFACE_LINK_LIBRARIES "glm::glm;${_gfx_link_only}")
    if(_gfx_with_window)
        set_property(TARGET gfx_framework APPEND PROPERTY INTERFACE_COMPILE_DEFINITIONS GFX_HAVE_GLFW=1)
    endif()
else()
    add_library(gfx_framework STATIC ${GFX_FRAMEWORK_SOURCES})
    target_include_directories(gfx_framework PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
    target_link_libraries(gfx_framework PUBLIC glm::glm PRIVATE ${_gfx_framework_private_deps})
    gfx_target_warnings(gfx_framework)
    if(_gfx_with_window)
        target_compile_definitions(gfx_framework PUBLIC GFX_HAVE_GLFW=1)
    endif()
endif()
add_library(gfx::framework ALIAS gfx_framework)

# Headless OpenGL: OSMesa where Mesa still ships it, EGL surfaceless always.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/headless.cpp" AND (GFX_HAVE_OSMESA OR GFX_HAVE_EGL))
    add_library(gfx_headless STATIC src/headless.cpp)
    add_library(gfx::headless ALIAS gfx_headless)
    target_link_libraries(gfx_headless PUBLIC gfx_framework PRIVATE OpenGL::OpenGL)
    if(GFX_HAVE_OSMESA)
        target_link_libraries(gfx_headless PRIVATE PkgConfig::OSMESA)
        target_compile_definitions(gfx_headless PUBLIC GFX_HAVE_OSMESA=1)
    endif()
    if(GFX_HAVE_EGL)
        target_link_libraries(gfx_headless PRIVATE OpenGL::EGL)
        target_compile_definitions(gfx_headless PUBLIC GFX_HAVE_EGL=1)
    endif()
    gfx_target_warnings(gfx_headless)
endif()

foreach(line IN LISTS GFX_LEFT_OUT)
    message(STATUS "gfxlabs: left out ${line}")
endforeach()
