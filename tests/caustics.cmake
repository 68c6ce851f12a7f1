# The caustics lab from the outside (tests/caustics_check.sh): --sweep's table and plot, bad
# parameters, the flat-water case's file. The lab contract itself is the generated contract test's.
if(TARGET solution-caustics)
    foreach(check IN ITEMS sweep bad_input flat_water)
        add_test(NAME caustics.${check}
                 COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/caustics_check.sh" ${check}
                         $<TARGET_FILE:solution-caustics>)
        set_tests_properties(caustics.${check} PROPERTIES TIMEOUT 120)
    endforeach()
endif()
