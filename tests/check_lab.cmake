# gfx-grade check-lab (grader/cli/check_lab_command.cpp) on every declared lab,
# with the binaries of this build, each case at most GFX_CONTRACT_MAX_SIDE
# pixels a side (seconds a lab): the manifests hold together with the code.
#   check_lab.<lab>             the lab's manifests (lab.toml, hidden.toml) pass
#   check_lab.broken.<fault>    the broken mini-lab (tests/contract/) with one fault:
#                               reported, and the same lab without it passes
#                               (stubs_pass: a case the stubs pass beside one
#                               they fail, a notice; stubs_pass_alone: with none)
set(GFX_CONTRACT_MAX_SIDE 48 CACHE STRING "Largest side the contract test renders a case at")  # as contract.cmake
if(TARGET gfx-grade)
    get_property(_check_labs GLOBAL PROPERTY GFX_DECLARED_LABS)
    foreach(_entry IN LISTS _check_labs)
        string(REGEX REPLACE "\\|.*$" "" _prefix "${_entry}")
        string(REGEX REPLACE "^.*\\|" "" _lab "${_entry}")
        get_property(_manifest GLOBAL PROPERTY GFX_LAB_MANIFEST_${_prefix}${_lab})
        get_filename_component(_labs_root "${_manifest}" DIRECTORY)
        get_filename_component(_labs_root "${_labs_root}" DIRECTORY)
        set(_binaries --student-binary $<TARGET_FILE:${_prefix}lab-${_lab}>)
        if(TARGET ${_prefix}solution-${_lab})  # a student release: the stubs and the golden images
            list(APPEND _binaries --solution-binary $<TARGET_FILE:${_prefix}solution-${_lab}>)
        endif()
        add_test(NAME check_lab.${_prefix}${_lab}
                 COMMAND gfx-grade check-lab ${_lab} --labs-root "${_labs_root}" ${_binaries}
                         --max-side ${GFX_CONTRACT_MAX_SIDE} -j 2 --work "${CMAKE_BINARY_DIR}/check-lab-work")
        set_tests_properties(check_lab.${_prefix}${_lab} PROPERTIES TIMEOUT 300 COST 10)
    endforeach()
    foreach(_fault IN ITEMS none unread_param extra_stub stub_in_solution missing_asset missing_scene
                            undeclared_param missing_reference unknown_key stubs_pass stubs_pass_alone)
        add_test(NAME check_lab.broken.${_fault}
                 COMMAND bash "${CMAKE_CURRENT_LIST_DIR}/check_lab_test.sh" ${_fault} $<TARGET_FILE:gfx-grade>
                         "${CMAKE_SOURCE_DIR}" $<TARGET_FILE:broken-lab-student> $<TARGET_FILE:broken-lab-solution>)
        set_tests_properties(check_lab.broken.${_fault} PROPERTIES TIMEOUT 60)
    endforeach()
endif()
