# Integration tests of the scanline lab (included by tests/CMakeLists.txt):
# the student variant runs on its stubs and names them; the solution passes
# every case of labs/scanline/lab.toml with exit 0 and no NaN.
set(_scanline_check "${CMAKE_CURRENT_LIST_DIR}/scanline_check.sh")
if(TARGET lab-scanline)
    add_test(NAME scanline.student_stubs
             COMMAND bash "${_scanline_check}" student $<TARGET_FILE:lab-scanline>)
    set_tests_properties(scanline.student_stubs PROPERTIES TIMEOUT 120)
endif()
if(TARGET solution-scanline)
    add_test(NAME scanline.solution_cases
             COMMAND bash "${_scanline_check}" solution $<TARGET_FILE:solution-scanline>)
    set_tests_properties(scanline.solution_cases PROPERTIES TIMEOUT 300 COST 7)  # ASan builds are slow; COST: see grader.cmake
endif()
