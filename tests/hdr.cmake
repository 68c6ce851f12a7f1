# The hdr lab from the outside (tests/hdr_check.sh): float formats through gfx-grade diff,
# --sweep, bad image files, NaN input. The lab contract itself is the generated contract test's.
if(TARGET solution-hdr AND TARGET gfx-grade)
    foreach(check IN ITEMS formats sweep bad_input nan_input)
        add_test(NAME hdr.${check}
                 COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/hdr_check.sh" ${check}
                         $<TARGET_FILE:solution-hdr> $<TARGET_FILE:gfx-grade>)
        set_tests_properties(hdr.${check} PROPERTIES TIMEOUT 120)
    endforeach()
endif()
