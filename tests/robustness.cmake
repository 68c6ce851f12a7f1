# The grader against hostile submissions (tests/robustness_test.sh). Both
# checks grade the same class in one work folder of their own, so that they
# run beside the grader tests: hostile_batch builds every submission and grades
# the class uninterrupted; kill_and_resume, its fixture's user, reuses those
# builds, kills a second batch of the class part-way, resumes it and compares
# the two.
if(TARGET gfx-grade)
    foreach(check IN ITEMS hostile_batch kill_and_resume)
        add_test(NAME robustness.${check}
                 COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/robustness_test.sh" ${check}
                         $<TARGET_FILE:gfx-grade> "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/robustness-work"
                         "${CMAKE_BINARY_DIR}/robustness")
        # 77: the sandbox cannot isolate here (gfx-grade doctor), skipped.
        set_tests_properties(robustness.${check} PROPERTIES TIMEOUT 1200 RESOURCE_LOCK robustness-work
                                                            SKIP_RETURN_CODE 77)
    endforeach()
    # COST: seconds, as in grader.cmake (a fixture's setup starts first anyway).
    # They build the framework in their work folder after grader.framework has
    # built it in the grader tests' (tests/grader.cmake): the same compile
    # commands, every object then from ccache.
    set_tests_properties(robustness.hostile_batch PROPERTIES FIXTURES_SETUP robustness-class
                                                             FIXTURES_REQUIRED grade-framework COST 120)
    set_tests_properties(robustness.kill_and_resume PROPERTIES FIXTURES_REQUIRED robustness-class COST 40)
endif()
