# Running processes: untrusted ones in the sandbox (bubblewrap, cgroups,
# rlimits) and the grader's own tools (cmake, git). Knows nothing of labs,
# images or reports.
add_library(gfx_grader_sandbox STATIC folder_usage.cpp process.cpp run_uid.cpp sandbox.cpp system_files.cpp
            tree_cpu.cpp tree_listing.cpp)
target_include_directories(gfx_grader_sandbox PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(gfx_grader_sandbox PUBLIC gfx::framework PRIVATE fmt::fmt Threads::Threads)
gfx_target_warnings(gfx_grader_sandbox)
