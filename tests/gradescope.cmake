# tools/gradescope/run_autograder on the fixture lab (tests/gradescope_test.sh),
# in the grader tests' work folder and under their lock, so that the fixture's
# framework and solution are built once for both.
if(TARGET gfx-grade)
    foreach(check_cost IN ITEMS solution:8 compile_error:8 no_lab:1 link_to_solutions:1 no_grader:1)
        string(REPLACE ":" ";" check_cost "${check_cost}")
        list(GET check_cost 0 check)
        list(GET check_cost 1 cost)
        add_test(NAME gradescope.${check}
                 COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/gradescope_test.sh" ${check} $<TARGET_FILE:gfx-grade>
                         "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/grade-work")
        set_tests_properties(gradescope.${check} PROPERTIES TIMEOUT 600 RESOURCE_LOCK grade-fixture COST ${cost})
    endforeach()
endif()
