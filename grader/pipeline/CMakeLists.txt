# Grading one submission: snapshot, build, run each case in the sandbox,
# compare with the reference, score; and what surrounds it: archives, a class
# folder and its shards, the student release.
add_library(gfx_grader_pipeline STATIC archive.cpp batch.cpp build_script.cpp case_runner.cpp compiler_log.cpp grade.cpp
                                       hash.cpp layout.cpp release.cpp sanitize.cpp scoring.cpp snapshot.cpp work_lock.cpp
                                       source_tree.cpp stub_cases.cpp stub_credit.cpp)
target_include_directories(gfx_grader_pipeline PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(gfx_grader_pipeline
    PUBLIC gfx::framework gfx_grader_report
    PRIVATE gfx_grader_sandbox gfx_metrics nlohmann_json::nlohmann_json fmt::fmt tomlplusplus::tomlplusplus
            Threads::Threads PkgConfig::CRYPTO)
# The grader's own copy of gfxlabs when --repo is not given.
target_compile_definitions(gfx_grader_pipeline PRIVATE GFX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Whether this build treats warnings as errors: the grader's trusted builds of
# the framework and the solutions do the same (grade.cpp, trusted_configure).
target_compile_definitions(gfx_grader_pipeline PRIVATE GFX_GRADER_WERROR=$<BOOL:${GFX_WERROR}>)
gfx_target_warnings(gfx_grader_pipeline)
