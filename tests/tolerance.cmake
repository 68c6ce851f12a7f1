# gfx-grade tolerance (grader/cli/tolerance_command.cpp) end to end on a copy
# of the fixture lab (tests/tolerance_command_test.sh): the untouched lab has
# no flag, a planted spread makes its tolerance-0 float case too tight. In the
# grader tests' work folder (the framework is built once for all of them).
if(TARGET gfx-grade)
    add_test(NAME grader.tolerance
             COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/tolerance_command_test.sh" $<TARGET_FILE:gfx-grade>
                     "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/grade-work")
    set_tests_properties(grader.tolerance PROPERTIES TIMEOUT 600 RESOURCE_LOCK grade-fixture COST 40)
endif()
