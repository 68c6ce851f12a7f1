# tools/slurm-grade and its two checks (tools/check-merge, tools/compare-classes),
# without Slurm and without grading: a second. The Slurm run itself is opt-in
# (tools/setup.sh --slurm, then tools/slurm-grade; docs/instructor.md).
find_program(GFX_PYTHON3_FOR_SLURM python3)
if(GFX_PYTHON3_FOR_SLURM)
    add_test(NAME tools.slurm_grade
             COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/slurm_grade_test.sh" "${CMAKE_SOURCE_DIR}"
                     "${CMAKE_BINARY_DIR}/slurm-grade-test")
    set_tests_properties(tools.slurm_grade PROPERTIES TIMEOUT 60)
endif()
