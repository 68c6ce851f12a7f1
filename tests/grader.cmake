# gfx-grade end to end (tests/grader_test.sh). Every check grades in one work
# folder, so that the framework is built once for all of them and each set of
# solutions once (the grader locks the folder while it builds them, and
# configures a build folder only once). The checks that grade the same tree
# (the fixture's solution, say) would share its build folder too: each group
# below runs one at a time, the groups beside each other.
if(TARGET gfx-grade)
    set(_grade_test "${CMAKE_CURRENT_SOURCE_DIR}/grader_test.sh")
    # On the fixture lab.
    set(_grade_work "${CMAKE_BINARY_DIR}/grade-work")
    foreach(check IN ITEMS fixture_solutions fixture_unsandboxed fixture_stubs fixture_one_wrong fixture_compile_error
                           fixture_missing_file fixture_golden fixture_batch bad_input)
        add_test(NAME grader.${check}
                 COMMAND bash "${_grade_test}" ${check} $<TARGET_FILE:gfx-grade> "${CMAKE_SOURCE_DIR}" "${_grade_work}")
        set_tests_properties(grader.${check} PROPERTIES TIMEOUT 600 RESOURCE_LOCK grade-fixture)
    endforeach()
    # The framework built in the work folder before the robustness checks build
    # it in theirs (tests/robustness.cmake): theirs then comes from ccache.
    add_test(NAME grader.framework
             COMMAND bash "${_grade_test}" framework $<TARGET_FILE:gfx-grade> "${CMAKE_SOURCE_DIR}" "${_grade_work}")
    set_tests_properties(grader.framework PROPERTIES TIMEOUT 600 FIXTURES_SETUP grade-framework)
    # On the real labs; a student release has no solutions to grade.
    set(_real_checks labs_not_attempted)
    if(EXISTS "${GFX_SOLUTIONS_ROOT}")
        list(APPEND _real_checks solutions_full bless_check labs_feedback)
    endif()
    foreach(check IN LISTS _real_checks)
        add_test(NAME grader.${check}
                 COMMAND bash "${_grade_test}" ${check} $<TARGET_FILE:gfx-grade> "${CMAKE_SOURCE_DIR}" "${_grade_work}")
        set_tests_properties(grader.${check} PROPERTIES TIMEOUT 1200 RESOURCE_LOCK grade-labs)
    endforeach()
    # What the release holds, and that its check finds each planted leak (seconds).
    if(EXISTS "${GFX_SOLUTIONS_ROOT}")
        add_test(NAME grader.release_contents
                 COMMAND bash "${_grade_test}" release_contents $<TARGET_FILE:gfx-grade> "${CMAKE_SOURCE_DIR}" "${_grade_work}")
        set_tests_properties(grader.release_contents PROPERTIES TIMEOUT 120)
    endif()
    # The release: its labs graded from its temporary folder, beside the others.
    if(EXISTS "${GFX_SOLUTIONS_ROOT}")
        add_test(NAME grader.release
                 COMMAND bash "${_grade_test}" release $<TARGET_FILE:gfx-grade> "${CMAKE_SOURCE_DIR}" "${_grade_work}")
        set_tests_properties(grader.release PROPERTIES TIMEOUT 1200)
    endif()
    # COST, about the seconds each takes on two cores: a fresh build folder has
    # no timings yet, and ctest starts the costliest first. So the groups above
    # go on beside each other from the start, and the run ends with the many
    # short tests spread over the cores rather than one long test alone.
    foreach(check_cost IN ITEMS framework:50 fixture_solutions:90 fixture_unsandboxed:4 fixture_stubs:10
                                fixture_one_wrong:9
                                fixture_compile_error:8 fixture_missing_file:2 fixture_golden:12
                                fixture_batch:25 bad_input:1 labs_not_attempted:70 solutions_full:45
                                bless_check:6 labs_feedback:60 release:160)
        string(REPLACE ":" ";" check_cost "${check_cost}")
        list(GET check_cost 0 check)
        list(GET check_cost 1 cost)
        if(TEST grader.${check})
            set_tests_properties(grader.${check} PROPERTIES COST ${cost})
        endif()
    endforeach()
endif()
