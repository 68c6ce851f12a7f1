# Catch2 v2 unit tests (one executable per file, each TEST_CASE its own ctest
# test unless GFX_TESTS_PER_EXECUTABLE) and integration tests that drive the
# binaries from the outside.
find_package(Catch2 2 REQUIRED)  # Debian's catch2 (v2)
include(Catch)

set(GFX_FIXTURE_SUBMISSION_DIR "${CMAKE_CURRENT_SOURCE_DIR}/fixture_lab/labs/fixture" CACHE PATH
    "Student tree of the fixture lab (tests point it elsewhere)")
add_subdirectory(fixture_lab/labs/fixture "${CMAKE_BINARY_DIR}/tests/fixture")

# Each tests/<name>_test.cpp is its own executable test-<name>, so that one
# module's test being rewritten never stops the others from building. Every
# test links the framework (and headless GL and the grader's library where
# built); tests/<lab>_test.cpp and tests/<lab>_<topic>_test.cpp also link
# that lab's solution code.
# GFX_TESTS_PER_EXECUTABLE (the asan-ci preset): each executable is one ctest
# test, unit.<name>, that runs all its cases in one process. Under the
# sanitizers a process's start and exit (shadow memory, the leak check) cost
# ~0.15 s, more than most cases: 380 processes were half of that stage's time.
option(GFX_TESTS_PER_EXECUTABLE "One ctest test per unit test executable, not one per case" OFF)
add_library(gfx_catch_main OBJECT test_main.cpp)
target_link_libraries(gfx_catch_main PUBLIC Catch2::Catch2)
# Catch2's own implementation (third-party: the runner, its reporters) is the
# costliest file of the build, and of the sanitizer build the more so. At -O1,
# and there without the instrumentation, which is for our code (the runtime's
# checks of every allocation still cover it), it compiles in a fifth of the time.
target_compile_options(gfx_catch_main PRIVATE -O1 $<$<BOOL:${GFX_SANITIZE}>:-fno-sanitize=all>)
file(GLOB GFX_UNIT_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
foreach(source IN LISTS GFX_UNIT_TEST_SOURCES)
    get_filename_component(name "${source}" NAME_WE)
    string(REGEX REPLACE "_test$" "" name "${name}")
    set(target test-${name})
    # tests/<lab>_test.cpp and tests/<lab>_<topic>_test.cpp test that lab.
    string(REGEX REPLACE "_.*$" "" lab "${name}")
    if(EXISTS "${GFX_LABS_ROOT}/${lab}" AND NOT TARGET solution-${lab}-lib)
        continue()  # a student release: the lab's tests need its solution
    endif()
    add_executable(${target} "${source}" $<TARGET_OBJECTS:gfx_catch_main>)
    target_link_libraries(${target} PRIVATE gfx::framework Catch2::Catch2 nlohmann_json::nlohmann_json)
    foreach(optional gfx::headless gfx_metrics gfx_grader_lib solution-${lab}-lib)
        if(TARGET ${optional})
            target_link_libraries(${target} PRIVATE ${optional})
        endif()
    endforeach()
    target_compile_definitions(${target} PRIVATE
        GFX_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
        GFX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
        GFX_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gfx_target_warnings(${target})
    # A check that cannot run here says so with the marker (GFX_SKIPPED in
    # tests/sandbox_test.cpp): ctest reports it skipped, never passed. Such an
    # executable's cases stay tests of their own, whatever GFX_TESTS_PER_EXECUTABLE
    # says: one skipped case must not make the others' run count as skipped.
    file(READ "${source}" _test_text)
    # Read at configure time: a marker added later must configure again.
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${source}")
    string(FIND "${_test_text}" "GFX_SKIPPED" _skips)
    if(GFX_TESTS_PER_EXECUTABLE AND _skips EQUAL -1)
        add_test(NAME unit.${name} COMMAND ${target})
        set_tests_properties(unit.${name} PROPERTIES TIMEOUT 600)
    else()
        catch_discover_tests(${target} TEST_PREFIX "unit.${name}."
                             PROPERTIES TIMEOUT 120 SKIP_REGULAR_EXPRESSION "GFX-TEST-SKIPPED:")
    endif()
endforeach()

# Further integration tests register themselves from tests/*.cmake; the lab
# contract of every declared lab, the fixture's included, is tests/contract.cmake's.
file(GLOB GFX_TEST_MODULES "${CMAKE_CURRENT_SOURCE_DIR}/*.cmake")
foreach(module IN LISTS GFX_TEST_MODULES)
    include("${module}")
endforeach()
