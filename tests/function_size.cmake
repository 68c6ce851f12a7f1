# No function in grader/ over 80 lines (tools/function_size.py, a tiny
# parser: a second each), and the check shown to find one.
find_program(GFX_PYTHON3 python3)
if(GFX_PYTHON3 AND EXISTS "${CMAKE_SOURCE_DIR}/grader")
    foreach(check IN ITEMS grader catches)
        add_test(NAME style.function_size_${check}
                 COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/function_size_test.sh" ${check} "${CMAKE_SOURCE_DIR}")
        set_tests_properties(style.function_size_${check} PROPERTIES TIMEOUT 60)
    endforeach()
endif()
