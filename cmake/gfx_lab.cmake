# gfx_add_lab(NAME <lab> MAIN <main.cpp> [SOURCES <other given .cpp files...>]
#             [LIBRARIES <libs...>] [MANIFEST <lab.toml>] [DIR <folder>]
#             [SOLUTION_DIR <folder>] [SUBMISSION_DIR <folder>])
#
# Declares a lab once and builds its variants from the same given code:
#   <prefix>lab-<lab>       the student files taken from ${GFX_SUBMISSION_DIR}/<lab>/
#   <prefix>solution-<lab>  the student files taken from solutions/<lab>/
# Everything but MAIN also goes into a static library <variant>-<lab>-lib, so
# that tests/<lab>_test.cpp can call the solution's functions directly.
# The student files are the ones lab.toml lists in `student_files`; they are
# copied into the build tree first, so that a submission's own copy of a given
# header can never shadow the real one (#include "x.h" looks beside the file).
function(gfx_add_lab)
    cmake_parse_arguments(LAB "" "NAME;MAIN;MANIFEST;DIR;TARGET_PREFIX;SOLUTION_DIR;SUBMISSION_DIR" "SOURCES;LIBRARIES" ${ARGN})
    if(NOT LAB_DIR)
        set(LAB_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    endif()
    if(NOT LAB_MANIFEST)
        set(LAB_MANIFEST "${LAB_DIR}/lab.toml")
    endif()
    if(NOT LAB_SUBMISSION_DIR)
        set(LAB_SUBMISSION_DIR "${GFX_SUBMISSION_DIR}/${LAB_NAME}")
    endif()
    if(NOT LAB_SOLUTION_DIR)
        set(LAB_SOLUTION_DIR "${GFX_SOLUTIONS_ROOT}/${LAB_NAME}")
    endif()
    gfx_read_student_files("${LAB_MANIFEST}" student_files)

    set(variants lab)
    if(GFX_BUILD_SOLUTIONS AND EXISTS "${LAB_SOLUTION_DIR}")
        list(APPEND variants solution)
    endif()
    foreach(variant IN LISTS variants)
        if(variant STREQUAL "lab")
            set(from "${LAB_SUBMISSION_DIR}")
        else()
            set(from "${LAB_SOLUTION_DIR}")
        endif()
        set(target "${LAB_TARGET_PREFIX}${variant}-${LAB_NAME}")
        set(copy_dir "${CMAKE_CURRENT_BINARY_DIR}/${variant}-student-files")
        set(student_sources "")
        foreach(file IN LISTS student_files)
            if(NOT EXISTS "${from}/${file}")
                message(FATAL_ERROR "gfxlabs: ${target}: student file ${from}/${file} is missing")
            endif()
            configure_file("${from}/${file}" "${copy_dir}/${file}" COPYONLY)
            # CUDA files only where CUDA is enabled (cmake/gfx_cuda.cmake); the
            # CPU path builds without them.
            if(file MATCHES "\\.cu$" AND NOT GFX_HAVE_CUDA)
                continue()
            endif()
            if(file MATCHES "\\.(c|cc|cpp|cu)$")
                list(APPEND student_sources "${copy_dir}/${file}")
            endif()
        endforeach()
        set(given "")
        foreach(src IN LISTS LAB_SOURCES)
            list(APPEND given "${LAB_DIR}/${src}")
        endforeach()
        set(lib "${target}-lib")
        add_library(${lib} STATIC ${given} ${student_sources})
        # Student files first, so their headers win over nothing but themselves.
        target_include_directories(${lib} PUBLIC "${copy_dir}" "${LAB_DIR}")
        target_link_libraries(${lib} PUBLIC gfx::framework ${LAB_LIBRARIES})
        target_compile_definitions(${lib} PUBLIC
            GFX_LAB_NAME="${LAB_NAME}"
            GFX_LAB_MANIFEST="${LAB_MANIFEST}"
            GFX_LAB_VARIANT="${variant}")
        gfx_target_warnings(${lib})
        add_executable(${target} "${LAB_DIR}/${LAB_MAIN}")
        target_link_libraries(${target} PRIVATE ${lib})
        gfx_target_warnings(${target})
        set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
    endforeach()
endfunction()

# Reads `student_files = ["a.cpp", "b.h"]` from a lab manifest (one line).
function(gfx_read_student_files manifest out_var)
    if(NOT EXISTS "${manifest}")
        message(FATAL_ERROR "gfxlabs: lab manifest ${manifest} not found")
    endif()
    file(STRINGS "${manifest}" lines REGEX "^[ \t]*student_files[ \t]*=")
    list(LENGTH lines n)
    if(NOT n EQUAL 1)
        message(FATAL_ERROR "gfxlabs: ${manifest}: expected one line `student_files = [...]`")
    endif()
    string(REGEX MATCHALL "\"[^\"]+\"" quoted "${lines}")
    set(files "")
    foreach(q IN LISTS quoted)
        string(REPLACE "\"" "" f "${q}")
        list(APPEND files "${f}")
    endforeach()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${manifest}")
    set(${out_var} "${files}" PARENT_SCOPE)
endfunction()
