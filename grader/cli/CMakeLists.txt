# gfx-grade's subcommands (a library, so that tests and bench/diff call them)
# and main(), which parses the flags.
add_library(gfx_grader_cli STATIC batch_command.cpp bless_command.cpp check_lab_command.cpp diff_command.cpp doctor_command.cpp
                                  grade_command.cpp gradescope_command.cpp merge_command.cpp release_command.cpp
                                  tolerance.cpp tolerance_command.cpp)
target_include_directories(gfx_grader_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(gfx_grader_cli
    PUBLIC gfx::framework gfx_grader_pipeline gfx_metrics gfx_grader_report
           nlohmann_json::nlohmann_json
    PRIVATE gfx_grader_sandbox fmt::fmt Threads::Threads)
gfx_target_warnings(gfx_grader_cli)

add_executable(gfx-grade main.cpp)
target_link_libraries(gfx-grade PRIVATE gfx_grader_cli CLI11::CLI11 fmt::fmt)
gfx_target_warnings(gfx-grade)
set_target_properties(gfx-grade PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
