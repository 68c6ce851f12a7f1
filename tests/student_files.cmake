# Student files compile where they are (cmake/gfx_lab.cmake), so that compiler
# errors, breakpoints and compile_commands.json name labs/<lab>/<file>; the
# labs' manifests are read as TOML (cmake/gfx_manifest.py).
set(_student_files_labs "")
foreach(_dir IN LISTS _gfx_lab_dirs)
    get_filename_component(_lab "${_dir}" NAME)
    if(TARGET lab-${_lab}-lib)
        list(APPEND _student_files_labs ${_lab})
    endif()
endforeach()
set(_student_files_check "${CMAKE_CURRENT_SOURCE_DIR}/student_files_check.py")
if(_student_files_labs AND GFX_SUBMISSION_DIR STREQUAL "${GFX_LABS_ROOT}")
    add_test(NAME student_files.in_place
             COMMAND "${Python3_EXECUTABLE}" "${_student_files_check}" in_place "${CMAKE_SOURCE_DIR}"
                     "${CMAKE_BINARY_DIR}" "${GFX_SOLUTIONS_ROOT}" ${_student_files_labs})
    set_tests_properties(student_files.in_place PROPERTIES TIMEOUT 60)
endif()
add_test(NAME student_files.manifest_reader
         COMMAND "${Python3_EXECUTABLE}" "${_student_files_check}" manifest_reader "${CMAKE_SOURCE_DIR}")
set_tests_properties(student_files.manifest_reader PROPERTIES TIMEOUT 60)
