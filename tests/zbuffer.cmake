# The zbuffer lab from the outside (tests/zbuffer_contract.sh): the student variant runs, writes
# its image and exits 3 naming its stubs; the solution exits 0 on every case of lab.toml.
if(TARGET lab-zbuffer)
    set(_zb_script "${CMAKE_CURRENT_SOURCE_DIR}/zbuffer_contract.sh")
    foreach(check IN ITEMS student_stubs student_one_task)
        add_test(NAME zbuffer.${check}
                 COMMAND bash "${_zb_script}" ${check} $<TARGET_FILE:lab-zbuffer>)
        set_tests_properties(zbuffer.${check} PROPERTIES TIMEOUT 60)
    endforeach()
endif()
if(TARGET solution-zbuffer)
    add_test(NAME zbuffer.solution_cases
             COMMAND bash "${_zb_script}" solution_cases $<TARGET_FILE:solution-zbuffer>)
    # 32 processes; slow under ASan or load. COST: seconds, see grader.cmake.
    set_tests_properties(zbuffer.solution_cases PROPERTIES TIMEOUT 300 COST 40)
endif()
