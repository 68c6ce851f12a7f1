# The students' GitHub Actions workflow (tools/ci/student-workflow.yml, which the
# release carries as .github/workflows/grade.yml) and the instructors' class
# matrix (tools/ci/class-matrix.yml): yamllint and their structure
# (workflow.lint, skipped where yamllint is missing), and each structural check
# catching its fault (workflow.faults, which also runs the steps in a stand-in
# checkout with each of a set of broken steps: tests/workflow_run.py). Seconds.
# grader.release runs its steps in a clone of the release.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
    set(_workflow "${CMAKE_SOURCE_DIR}/tools/ci/student-workflow.yml")
    set(_matrix "${CMAKE_SOURCE_DIR}/tools/ci/class-matrix.yml")
    foreach(check IN ITEMS lint faults)
        add_test(NAME workflow.${check}
                 COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/workflow_check.py" ${check} "${_workflow}" "${_matrix}")
        set_tests_properties(workflow.${check} PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
    endforeach()
endif()
