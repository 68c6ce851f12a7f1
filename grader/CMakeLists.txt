# gfx-grade: build, run, compare, score, report (docs/design.md, "The layers").
#
# One static library per folder, each linking only what it uses, so that the
# link lines state the layers (an arrow: "may use"):
#
#   cli       the subcommands and main()   -> pipeline, report, metrics, sandbox
#   pipeline  grading one submission       -> sandbox, report, metrics
#   report    results and their formats    -> metrics (what a comparison measured)
#   sandbox   running processes            -> the framework only
#   metrics   the image comparison         -> the framework only
#
# Headers are included from here ("report/report.h"). A link check per
# library (<library>_link_check below) makes the arrows binding: each
# library's objects, every one of them, must link with its own dependencies
# alone, so that a call into a layer it does not link fails the build.
pkg_check_modules(CRYPTO REQUIRED IMPORTED_TARGET libcrypto)  # libssl-dev

# gfx_metrics, the image comparison (metrics/), comes from the root CMakeLists.txt:
# the tests build it without the grader too.
add_subdirectory(report)   # gfx_grader_report
add_subdirectory(sandbox)  # gfx_grader_sandbox
add_subdirectory(pipeline) # gfx_grader_pipeline
add_subdirectory(cli)      # gfx_grader_cli and gfx-grade

# Everything but main(), for the unit tests and bench/diff.
add_library(gfx_grader_lib INTERFACE)
target_link_libraries(gfx_grader_lib INTERFACE gfx_grader_cli gfx_grader_pipeline gfx_grader_sandbox
                                               gfx_grader_report gfx_metrics)

# A static library never fails on a symbol it lacks; an executable that takes
# all of its objects (--whole-archive) and only its declared dependencies does.
foreach(library IN ITEMS gfx_metrics gfx_grader_report gfx_grader_sandbox gfx_grader_pipeline
                         gfx_grader_cli)
    add_executable(${library}_link_check link_check_main.cpp)
    target_link_libraries(${library}_link_check PRIVATE
                          "$<LINK_LIBRARY:WHOLE_ARCHIVE,${library}>")
endforeach()
