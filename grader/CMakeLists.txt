# gfx-grade: build, run, compare, score, report (DESIGN.md, "The grader").
pkg_check_modules(CRYPTO REQUIRED IMPORTED_TARGET libcrypto)  # libssl-dev
add_subdirectory(metrics)  # gfx_metrics: the image comparison, a library of its own
file(GLOB GFX_GRADER_LIB_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
list(FILTER GFX_GRADER_LIB_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(gfx_grader_lib STATIC ${GFX_GRADER_LIB_SOURCES})
target_include_directories(gfx_grader_lib PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(gfx_grader_lib PUBLIC gfx_metrics gfx::framework nlohmann_json::nlohmann_json fmt::fmt
                                     tomlplusplus::tomlplusplus Threads::Threads
                                     PRIVATE PkgConfig::STB PkgConfig::CRYPTO)
target_compile_definitions(gfx_grader_lib PUBLIC GFX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gfx_target_warnings(gfx_grader_lib)

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp")
    add_executable(gfx-grade src/main.cpp)
    target_link_libraries(gfx-grade PRIVATE gfx_grader_lib CLI11::CLI11)
    gfx_target_warnings(gfx-grade)
    set_target_properties(gfx-grade PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endif()
