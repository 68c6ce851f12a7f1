# tools/new-lab (docs/new-lab.md): its scaffold builds, blesses, grades "not
# attempted" at once and keeps the lab contract (gfx-contract-check). The
# grader builds only the scaffolded lab (its solution and its stubs, a few
# files each) against the framework of the grader tests' work folder, so the
# test takes seconds once that framework is built.
if(TARGET gfx-grade AND TARGET gfx-contract-check)
    add_test(NAME new_lab.scaffold
             COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/new_lab_test.sh" $<TARGET_FILE:gfx-grade>
                     "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/grade-work" "${CMAKE_BINARY_DIR}/new-lab-test"
                     $<TARGET_FILE:gfx-contract-check>)
    # After the grader test that builds the work folder's framework, where both
    # run: then this one builds only the demo lab. Alone, it builds the
    # framework itself (minutes on a loaded machine): hence the grader tests'
    # timeout.
    set_tests_properties(new_lab.scaffold PROPERTIES TIMEOUT 600 COST 40)
    if(TEST grader.fixture_solutions)
        set_tests_properties(new_lab.scaffold PROPERTIES DEPENDS grader.fixture_solutions)
    endif()
endif()
