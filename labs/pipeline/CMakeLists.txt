# The pipeline lab: given code (pipeline, texture, textures, scenes, opengl) plus the student
# files programs.cpp and filtering.cpp (listed in lab.toml's student_files).
# The OpenGL comparison needs the framework's headless context (gfx::headless); without it
# opengl_none.cpp says so at run time and everything else builds.
set(_pipeline_sources pipeline.cpp texture.cpp textures.cpp scenes.cpp sweep.cpp)
set(_pipeline_libs "")
if(TARGET gfx::headless)
    list(APPEND _pipeline_sources opengl.cpp)
    list(APPEND _pipeline_libs gfx::headless)
else()
    list(APPEND _pipeline_sources opengl_none.cpp)
endif()
gfx_add_lab(NAME pipeline MAIN main.cpp SOURCES ${_pipeline_sources} LIBRARIES ${_pipeline_libs})

# The bunny is compiled into the lab (a sandboxed grading run sees the lab's files, not assets/).
set(_bunny "${CMAKE_SOURCE_DIR}/assets/meshes/bunny.obj")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_bunny}")
file(READ "${_bunny}" _bunny_text)
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/generated/bunny_obj.inc"
     CONTENT "const char bunny_obj[] = R\"obj(@_bunny_text@)obj\";\n" @ONLY)
gfx_lab_compiled_targets(pipeline _pipeline_targets)
foreach(_target IN LISTS _pipeline_targets)
    target_include_directories(${_target} PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
endforeach()
