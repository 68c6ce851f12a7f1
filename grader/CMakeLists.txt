# gfx-grade: build, run, compare, score, report (DESIGN.md, "The grader").
pkg_check_modules(CRYPTO REQUIRED IMPORTED_TARGET libcrypto)  # libssl-dev
file(GLOB GFX_GRADER_LIB_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
list(FILTER GFX_GRADER_LIB_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(gfx_grader_lib STATIC ${GFX_GRADER_LIB_SOURCES})
target_include_directories(gfx_grader_lib PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(gfx_grader_lib PUBLIC gfx::framework nlohmann_json::nlohmann_json fmt::fmt
                                     tomlplusplus::tomlplusplus Threads::Threads
                                     PRIVATE PkgConfig::STB PkgConfig::CRYPTO)
target_compile_definitions(gfx_grader_lib PUBLIC GFX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gfx_target_warnings(gfx_grader_lib)
# The comparison's 32- and 64-byte vectors never cross a call that is not
# inlined (grader/src/simd.h), so GCC's note on their calling convention
# (changed in GCC 4.6) does not apply.
target_compile_options(gfx_grader_lib PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp")
    add_executable(gfx-grade src/main.cpp)
    target_link_libraries(gfx-grade PRIVATE gfx_grader_lib CLI11::CLI11)
    gfx_target_warnings(gfx-grade)
    set_target_properties(gfx-grade PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endif()
